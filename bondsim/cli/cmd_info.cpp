// `bondsim info MODEL [--json]`: the rigid bodies a multibody model declares (name,
// joint, mass, centre of mass, inertia, gravity), from its rigid_body annotations, and
// the joints of its joint annotations (index, URDF name, type, axis, mimic_of).
#include <iostream>
#include <memory>

#include "bondsim/cli/commands.h"
#include "bondsim/cli/model_args.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/body_info.h"
#include "bondsim/multibody/joint_info.h"

namespace bondsim::cli {

namespace {

int info_command(const ModelArgs& a, bool json) {
  const graph::LoadedModel loaded = graph::load_model(a.model, load_options(a));
  const auto bodies = multibody::rigid_bodies(loaded.system);
  // Joints (annotated by models that `bondsim import urdf` writes) beside the bodies.
  const auto joints = multibody::joints_json(loaded.system);
  if (json) {
    auto out = multibody::rigid_bodies_json(loaded.system.name, bodies);
    if (!joints.empty()) out["joints"] = joints;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << multibody::rigid_bodies_text(loaded.system.name, bodies);
    if (!joints.empty()) std::cout << multibody::joints_text(joints);
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ModelArgs>();
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("info", "list a model's rigid bodies: joint, mass, centre of mass, inertia");
  add_model_args(*sub, *a);
  sub->add_flag("--json", *json, "print JSON (name, joint, mass_kg, com_m, inertia_kgm2, gravity_mps2)");
  sub->callback([a, json, &exit_code] { exit_code = info_command(*a, *json); });
}

}  // namespace bondsim::cli
