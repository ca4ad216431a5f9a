// `bondsim-visual contacts SCRIPT [--pose v1,v2,...] [--parts DIR]...`: one line per
// contact point of each Contact pair of the script, in script order,
//   NAME d ax ay az bx by bz nx ny nz
// d the signed distance (mm, < 0 when penetrating), a and b the witness points on the
// pair's bodies A and B and n the unit normal from A towards B, in the script's root
// frame (number_format.h says why %.9f).  A pair that does not touch prints one line,
// d > 0 and its nearest points.  A script with no Contact statement has nothing to
// answer: an error on stderr and exit status 1, standard output left empty (so a tool
// reading the lines never mistakes it for a pair that is apart).

#include <iostream>
#include <memory>
#include <stdexcept>

#include "visual/cli/commands.h"
#include "visual/cli/number_format.h"
#include "visual/cli/scene_options.h"
#include "visual/scene/scene_contacts.h"

namespace bondsim::visual::cli {

namespace {

void print_vector(const Eigen::Vector3d& v) {
  std::cout << ' ' << fixed9(v.x()) << ' ' << fixed9(v.y()) << ' ' << fixed9(v.z());
}

}  // namespace

void add_contacts_command(CLI::App& app) {
  struct Options {
    SceneOptions scene;
    std::string pose;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "contacts",
      "print each Contact pair's points (mm) at a pose: NAME d ax ay az bx by bz nx ny nz");
  add_scene_options(*sub, opts->scene);
  add_pose_option(*sub, opts->pose);
  sub->callback([opts] {
    const Scene scene = load_scene_or_throw(opts->scene);
    if (scene.contacts.empty())
      throw std::runtime_error(opts->scene.script +
                               ": no Contact statement, expected at least one pair "
                               "(Contact NAME SIDE_A SIDE_B;) to query");
    const Pose pose = pose_or_throw(scene, opts->pose);
    const SceneContacts contacts(scene);
    for (std::size_t i = 0; i < scene.contacts.size(); ++i)
      for (const auto& p : contacts.query(i, pose)) {
        std::cout << scene.contacts[i].name << ' ' << fixed9(p.distance);
        print_vector(p.on_a);
        print_vector(p.on_b);
        print_vector(p.normal);
        std::cout << '\n';
      }
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("contacts: writing standard output failed");
  });
}

}  // namespace bondsim::visual::cli
