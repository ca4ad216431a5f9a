#pragma once
// Forward kinematics over a constant Scene and a separate pose (Pinocchio style: the
// model never changes, the state is passed in).  A pose holds one value per
// independent joint (every joint but the mimic joints, `follows`), in script order and
// scene units: radians for revolute joints, millimetres for prismatic ones.  A mimic
// joint's value follows from its leader's: q_k = times_k * q_j + plus_k.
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

// The number of values in a pose: the independent joints.
std::size_t pose_size(const Scene& scene);

// For each value of a pose, in order, the index in scene.joints of its joint.
std::vector<std::size_t> pose_joints(const Scene& scene);

// For each value of a pose, in order, its joint's type (what gives the value's unit).
std::vector<JointType> pose_joint_types(const Scene& scene);

// Every joint's value (scene.joints order) at `pose`, the mimic joints' included.
// Throws std::invalid_argument if pose.size() != pose_size(scene), or if a mimic
// joint's leader is not an earlier independent joint (a hand-built Scene).
Eigen::VectorXd joint_values(const Scene& scene, const Pose& pose);

// Throws std::invalid_argument as joint_values does, or if a joint's parent is not an
// earlier body (a hand-built Scene).
std::vector<Eigen::Isometry3d> body_frames(const Scene& scene, const Pose& pose);

// The same frames in the viewer frame (scene.system applied): what the renderer draws.
std::vector<Eigen::Isometry3d> viewer_body_poses(const Scene& scene, const Pose& pose);

Eigen::Vector3d probe_coordinates(const std::vector<Eigen::Isometry3d>& frames, const Probe& probe);

// One per scene.probes, in order.
std::vector<Eigen::Vector3d> probe_coordinates(const Scene& scene, const Pose& pose);

// The script's `initial` values (zero where none were given).
Pose initial_pose(const Scene& scene);

// From script units (degrees for revolute joints, mm for prismatic) to scene units.
// Throws std::invalid_argument naming both counts if values.size() != pose_size(scene).
Pose pose_from_script_units(const Scene& scene, const std::vector<double>& values);

// One message per independent joint beyond its limit, e.g.
//   "joint 2 at 140 deg is beyond its limit of +-136 deg"
// (the caller prints them as warnings; the pose is still drawn and probed).
std::vector<std::string> limit_violations(const Scene& scene, const Pose& pose);

}  // namespace bondsim::visual
