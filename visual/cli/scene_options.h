#pragma once
// What every subcommand that reads a script shares: the SCRIPT argument, --parts DIR,
// --pose v1,v2,..., loading with warnings on stderr.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "visual/scene/kinematics.h"
#include "visual/scene/scene.h"

namespace bondsim::visual::cli {

struct SceneOptions {
  std::string script;
  std::vector<std::string> parts;
};

// Adds the positional SCRIPT and the repeatable --parts DIR.
void add_scene_options(CLI::App& sub, SceneOptions& options);

// Loads the script (throws SourceError) and prints the scene's warnings on stderr.
Scene load_scene_or_throw(const SceneOptions& options);

// Adds --pose v1,v2,... (script units: degrees for revolute joints, mm for prismatic).
void add_pose_option(CLI::App& sub, std::string& pose_text);

// The pose --pose gave (empty text: the script's initial pose), in scene units; prints a
// warning on stderr for each joint beyond its limit.  Throws std::runtime_error on a bad
// value or a wrong count.
Pose pose_or_throw(const Scene& scene, const std::string& pose_text);

// Parses "v1,v2,..." (locale-independent decimal numbers); throws std::runtime_error
// naming the bad element.
std::vector<double> parse_value_list(const std::string& text, const std::string& option);

}  // namespace bondsim::visual::cli
