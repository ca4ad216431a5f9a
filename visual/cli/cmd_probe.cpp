// `bondsim-visual probe SCRIPT [--pose v1,v2,... | --poses FILE] [--parts DIR]...`: one
// line per probe of the script, "NAME x y z", the point's coordinates in mm in the frame
// of the body its `refer` names (number_format.h says why %.9f).  --poses: one pose
// "v1,v2,..." per line of FILE (blank lines skipped), the probes of each in turn, so that
// many poses cost one load of the scene.

#include <fstream>
#include <iostream>
#include <memory>

#include "visual/cli/commands.h"
#include "visual/cli/number_format.h"
#include "visual/cli/scene_options.h"
#include "visual/scene/kinematics.h"

namespace bondsim::visual::cli {

void add_probe_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string pose;
    std::string poses;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "probe", "print each probe point's coordinates (mm) at a pose: NAME x y z");
  add_scene_options(*sub, opts->scene);
  add_pose_option(*sub, opts->pose);
  sub->add_option("--poses", opts->poses, "a file of poses, one v1,v2,... per line: the probes at each")
      ->type_name("FILE")
      ->excludes("--pose");
  sub->callback([opts] {
    const Scene scene = load_scene_or_throw(opts->scene);
    auto print = [&](const Pose& pose) {
      const auto points = probe_coordinates(scene, pose);
      for (std::size_t i = 0; i < points.size(); ++i)
        std::cout << scene.probes[i].name << ' ' << fixed9(points[i].x()) << ' '
                  << fixed9(points[i].y()) << ' ' << fixed9(points[i].z()) << '\n';
    };
    if (opts->poses.empty()) {
      print(pose_or_throw(scene, opts->pose));
    } else {
      std::ifstream in(opts->poses);
      if (!in) throw std::runtime_error("--poses: cannot open '" + opts->poses + "', expected a readable file");
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        try {
          print(pose_or_throw(scene, line));
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(opts->poses + ":" + std::to_string(number) + ": " + e.what());
        }
      }
    }
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("probe: writing standard output failed");
  });
}

}  // namespace bondsim::visual::cli
