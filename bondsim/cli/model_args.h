#pragma once
// Turning the shared command-line model arguments into the front end's LoadOptions.

#include "bondsim/cli/commands.h"
#include "bondsim/graph/load_model.h"

namespace bondsim::cli {

// Throws std::runtime_error for a malformed --set.
graph::LoadOptions load_options(const ModelArgs& args);

}  // namespace bondsim::cli
