#include "visual/cli/scene_options.h"

#include <iostream>
#include <stdexcept>

#include "visual/script/lexer.h"
#include "visual/script/load_script.h"

namespace bondsim::visual::cli {

void add_scene_options(CLI::App& sub, SceneOptions& options) {
  sub.add_option("SCRIPT", options.script, "scene script (.scn)")->required();
  sub.add_option("--parts", options.parts,
                 "extra folder to search for Part meshes (repeatable; searched after the "
                 "script's folder, its parts/ and the project's models/parts, before "
                 "$BONDSIM_PARTS)")
      ->type_name("DIR")
      ->allow_extra_args(false);
}

Scene load_scene_or_throw(const SceneOptions& options) {
  BuildOptions build;
  for (const auto& d : options.parts) build.part_dirs.emplace_back(d);
  Scene scene = load_scene(options.script, build);
  for (const auto& w : scene.warnings) std::cerr << w << '\n';
  return scene;
}

void add_pose_option(CLI::App& sub, std::string& pose_text) {
  sub.add_option("--pose", pose_text,
                 "joint values v1,v2,... in script units (degrees for revolute joints, mm for "
                 "prismatic); default: the script's initial values")
      ->type_name("V1,V2,...");
}

std::vector<double> parse_value_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    std::string item = text.substr(from, comma - from);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    double v = 0.0;
    if (!parse_number(item, v))
      throw std::runtime_error(option + ": value " + std::to_string(values.size() + 1) + " '" +
                               item + "', expected a decimal number (values separated by ',')");
    values.push_back(v);
    if (comma == text.size()) break;
    from = comma + 1;
  }
  return values;
}

Pose pose_or_throw(const Scene& scene, const std::string& pose_text) {
  Pose pose = initial_pose(scene);
  if (!pose_text.empty()) {
    const auto values = parse_value_list(pose_text, "--pose");
    try {
      pose = pose_from_script_units(scene, values);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("--pose: ") + e.what());
    }
  }
  for (const auto& v : limit_violations(scene, pose))
    std::cerr << scene.source_file << ": warning: " << v << '\n';
  return pose;
}

}  // namespace bondsim::visual::cli
