// `bondsim-visual probe SCRIPT [--pose v1,v2,...] [--parts DIR]...`: one line per
// probe of the script, "NAME x y z", the point's coordinates in mm in the frame of the
// body its `refer` names (number_format.h says why %.9f).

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
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "probe", "print each probe point's coordinates (mm) at a pose: NAME x y z");
  add_scene_options(*sub, opts->scene);
  add_pose_option(*sub, opts->pose);
  sub->callback([opts] {
    const Scene scene = load_scene_or_throw(opts->scene);
    const Pose pose = pose_or_throw(scene, opts->pose);
    const auto points = probe_coordinates(scene, pose);
    for (std::size_t i = 0; i < points.size(); ++i)
      std::cout << scene.probes[i].name << ' ' << fixed9(points[i].x()) << ' '
                << fixed9(points[i].y()) << ' ' << fixed9(points[i].z()) << '\n';
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("probe: writing standard output failed");
  });
}

}  // namespace bondsim::visual::cli
