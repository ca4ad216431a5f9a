#pragma once
// The bond-graph model of a kinematic tree, as text of the modelling language on
// models/lib/multibody.bgm (docs/urdf.md documents the interface):
//   - one RigidBody per moving body (frame axes: its URDF link frame; origin: its centre
//     of mass), a FixedBody for the root; RevoluteJoint / PrismaticJoint per movable
//     joint, its axis in the parent's body frame; a body carrying several joints has the
//     first at its point b and the others at BodyPoint levers from it (1-junctions);
//   - per independent joint i: parameters q<i>_0, v<i>_0, tau<i>, damping<i>,
//     friction<i>; outputs q<i>_rad (q<i>_m), v<i>_radps (v<i>_mps), tau<i>_Nm (tau<i>_N);
//     the joint's effort is tau<i> - damping<i> qd - friction<i> qd / sqrt(qd^2 +
//     friction_speed^2) (a regularised Coulomb friction);
//   - a mimic joint follows its leader through a transformer (rate = multiplier x the
//     leader's rate), from q = multiplier q_leader_0 + offset;
//   - the bodies' initial poses and velocities as parameters computed from q<i>_0 and
//     v<i>_0 (so --set q2_0=0.5 poses the whole robot);
//   - outputs LINK_x_m, LINK_y_m, LINK_z_m: each moving body's frame origin in the base
//     frame; `annotate joint (...)` per movable joint for `bondsim info`;
//   - the ipc block sending the script's joints (rad, or mm) and receiving the scene's
//     probes.

#include <string>
#include <vector>

#include "bondsim/importers/urdf/kinematic_tree.h"

namespace bondsim::importers::urdf {

struct ModelNames {
  std::string model;
  std::vector<std::string> bodies;  // per Tree::bodies: the instance names
  std::vector<std::string> joints;  // per Tree::joints
};

// `probes`: the scene's probe names (the ipc block receives them); `source` names the
// URDF file in the header comment.
// Inputs from CSV files beside the model (the modelling language's table()):
//   efforts  columns t_s and tau<i>_Nm (tau<i>_N for a prismatic joint), linear between
//            rows: added to the constant tau<i> of the joints it has a column for;
//   drive    columns t_s and q<i>_rad (q<i>_m) for every independent joint: a kinematic
//            drive, each joint's rate the derivative of the natural cubic spline through
//            its positions, from q<i>_0 = the spline at t = 0; tau<i>_Nm (N) is then the
//            effort the drive needs (inverse dynamics, damping and friction included).
struct TableInputs {
  std::string efforts;
  std::vector<int> effort_columns;
  std::string drive;
};

// `sends`: the joints the ipc block sends, in the script's order (Tree::joints indices).
std::string model_text(const Tree& tree, const ModelNames& names, const std::vector<std::size_t>& sends,
                       const std::vector<std::string>& probes, const std::string& source,
                       const TableInputs& tables = {});

// The column names of joint i's effort and position in the CSV inputs.
std::string effort_column(const MovableJoint& joint);
std::string position_column(const MovableJoint& joint);

// Instance names for the tree's bodies and joints (identifiers, unique, clear of the
// generated parameter names).
ModelNames model_names(const Tree& tree, const std::string& model_name);

}  // namespace bondsim::importers::urdf
