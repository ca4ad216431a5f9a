#pragma once
// The rigid bodies a model declares (`annotate rigid_body (...)` in models/lib/
// multibody.bgm) read back from dae::System::annotations, for `bondsim info` and for
// tests that need the same inertias the model uses (the IRB 1600 torque test).
//
// Fields of a rigid_body annotation: joint (number; 0 for a fixed base), mass_kg,
// com_m (3-vector: the centre of mass in the body's joint frame at the zero pose, base
// axes), inertia_kgm2 (3x3 about the centre of mass, same axes), gravity_mps2
// (3-vector).  The body's name is the annotating instance's path.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bondsim/dae/system.h"

namespace bondsim::multibody {

struct RigidBodyInfo {
  std::string name;
  int joint = 0;
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gravity_mps2 = Eigen::Vector3d::Zero();
};

// Every rigid_body annotation, ordered by joint number (then name).  Throws
// SourceError at the annotation for a missing field or one of the wrong shape.
std::vector<RigidBodyInfo> rigid_bodies(const dae::System& sys);

// {"model": ..., "rigid_bodies": [{"name", "joint", "mass_kg", "com_m": [x, y, z],
//   "inertia_kgm2": [[...], [...], [...]], "gravity_mps2": [x, y, z]}, ...]}
nlohmann::ordered_json rigid_bodies_json(const std::string& model, const std::vector<RigidBodyInfo>& bodies);

// A table for people: one line per body.
std::string rigid_bodies_text(const std::string& model, const std::vector<RigidBodyInfo>& bodies);

}  // namespace bondsim::multibody
