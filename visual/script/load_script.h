#pragma once
// A script file -> Scene: read, tokenize, parse, build.  The one call the programs use.

#include <filesystem>

#include "visual/scene/scene.h"
#include "visual/script/build_scene.h"

namespace bondsim::visual {

// Throws SourceError (an unreadable file is "FILE: error: ...").
Scene load_scene(const std::filesystem::path& script_file, const BuildOptions& options = {});

}  // namespace bondsim::visual
