#pragma once
// The front end's entry point: model file -> bond graph -> dae::System.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"
#include "bondsim/graph/bond_graph.h"

namespace bondsim::graph {

struct LoadOptions {
  std::vector<std::filesystem::path> library_path;    // extra folders for `import` (--lib)
  std::map<std::string, double> parameter_overrides;  // "--set path=value" from the CLI
  // "--set path=EXPR" whose value is not a number: evaluated where the parameter is
  // declared (so it may name the parameters declared before it, e.g. --set k=4*m).
  std::map<std::string, std::string> parameter_expressions;
};

struct LoadedModel {
  BondGraph graph;
  dae::System system;
};

// `model` is resolved by lang::resolve_model_path (a file, <path>.bgm, or
// <path>/<basename>.bgm).  Throws SourceError for every problem in the model.
LoadedModel load_model(const std::filesystem::path& model, const LoadOptions& options);

// Same, from text already in memory (tests); imports resolve from `file`'s folder.
LoadedModel load_model_text(const std::string& text, const std::filesystem::path& file,
                            const LoadOptions& options);

}  // namespace bondsim::graph
