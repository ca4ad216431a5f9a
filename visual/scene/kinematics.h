#pragma once
// Forward kinematics over a constant Scene and a separate pose (Pinocchio style: the
// model never changes, the state is passed in).  A pose holds one value per joint in
// scene units: radians for revolute joints, millimetres for prismatic ones.
//
// Body k's frame in the model (system) frame is
//   M_k = M_m * offset_k * motion_k(q_k),   M_0 = identity,
// where m is the body joint k hangs on (Joint::parent, k-1 in a chain) and motion_k is
// the rotation by q_k about joint k's axis (revolute) or the translation by q_k along it
// (prismatic).  In the viewer frame it is system * M_k.
// A probe's coordinates are M_refer^-1 * M_body * local.translation(), in mm.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "visual/scene/scene.h"

namespace bondsim::visual {

using Pose = Eigen::VectorXd;

Eigen::Isometry3d joint_motion(const Joint& joint, double q);

// Throws std::invalid_argument if pose.size() != scene.joints.size(), or if a joint's
// parent is not an earlier body (a hand-built Scene).
std::vector<Eigen::Isometry3d> body_frames(const Scene& scene, const Pose& pose);

// The same frames in the viewer frame (scene.system applied): what the renderer draws.
std::vector<Eigen::Isometry3d> viewer_body_poses(const Scene& scene, const Pose& pose);

Eigen::Vector3d probe_coordinates(const std::vector<Eigen::Isometry3d>& frames, const Probe& probe);

// One per scene.probes, in order.
std::vector<Eigen::Vector3d> probe_coordinates(const Scene& scene, const Pose& pose);

// The script's `initial` values (zero where none were given).
Pose initial_pose(const Scene& scene);

// From script units (degrees for revolute joints, mm for prismatic) to scene units.
// Throws std::invalid_argument naming both counts if values.size() != joint count.
Pose pose_from_script_units(const Scene& scene, const std::vector<double>& values);

// One message per joint beyond its limit, e.g.
//   "joint 2 at 140 deg is beyond its limit of +-136 deg"
// (the caller prints them as warnings; the pose is still drawn and probed).
std::vector<std::string> limit_violations(const Scene& scene, const Pose& pose);

}  // namespace bondsim::visual
