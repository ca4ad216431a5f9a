// `bondsim import urdf FILE.urdf --out DIR [--package NAME=PATH]... [--name NAME]
// [--efforts CSV | --drive CSV]`: a
// robot's URDF -> DIR/NAME.bgm (the model) and DIR/NAME.scn (the scene script), with
// the meshes in DIR/parts/ (docs/urdf.md).
#include <cstdlib>
#include <iostream>
#include <memory>

#include "bondsim/cli/commands.h"
#include "bondsim/importers/urdf/import_urdf.h"

namespace bondsim::cli {

namespace {

struct ImportArgs {
  std::string urdf;
  std::string out;
  std::vector<std::string> packages;
  std::string name;
  std::string efforts;
  std::string drive;
};

int import_urdf_command(const ImportArgs& a) {
  importers::urdf::ImportOptions options;
  options.urdf = a.urdf;
  options.out = a.out;
  options.name = a.name;
  options.efforts = a.efforts;
  options.drive = a.drive;
  for (const auto& p : a.packages) options.packages.push_back(importers::urdf::parse_package_option(p));
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) options.ros_package_path = importers::urdf::split_search_path(env);
  const auto r = importers::urdf::import_urdf(options);
  std::cout << "imported " << a.urdf << ": " << r.bodies << " bodies, " << r.independent_joints
            << " independent joints, " << r.mimic_joints << " mimic joints, "
            << (r.floating_base ? "a free base, " : "") << r.parts << " mesh parts\n"
            << "  model " << r.model.string() << "\n  scene " << r.scene.string() << "\n";
  return 0;
}

}  // namespace

void add_import_command(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("import", "write a model and a scene script from a robot description");
  sub->require_subcommand(1);
  auto a = std::make_shared<ImportArgs>();
  CLI::App* urdf = sub->add_subcommand("urdf", "import a URDF: DIR/NAME.bgm, DIR/NAME.scn and DIR/parts/");
  urdf->add_option("FILE", a->urdf, "the URDF file")->required();
  urdf->add_option("--out", a->out, "the folder to write into (created if missing)")->required();
  urdf->add_option("--package", a->packages, "NAME=PATH: where package://NAME/... URIs point (repeatable; "
                                              "then $ROS_PACKAGE_PATH)");
  urdf->add_option("--name", a->name, "the model's name (default: the URDF robot name)");
  urdf->add_option("--efforts", a->efforts, "CSV of t_s, tau<i>_Nm (tau<i>_N) columns: joint efforts, linear "
                                             "between rows, added to the constant tau<i>");
  urdf->add_option("--drive", a->drive, "CSV of t_s, q<i>_rad (q<i>_m) for every joint: a kinematic drive "
                                         "(cubic spline); tau<i>_Nm are then the efforts it needs")
      ->excludes("--efforts");
  urdf->callback([a, &exit_code] { exit_code = import_urdf_command(*a); });
}

}  // namespace bondsim::cli
