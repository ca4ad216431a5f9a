#include "visual/scene/kinematics.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace bondsim::visual {

namespace {

void check_size(const Scene& scene, std::size_t n) {
  const std::size_t want = pose_size(scene);
  if (n == want) return;
  std::string per = "one per joint of " + scene.system_name;
  for (const Joint& j : scene.joints)
    if (j.follows != 0) {
      per = "one per independent joint of " + scene.system_name + "; joint " + std::to_string(j.index) +
            " follows joint " + std::to_string(j.follows);
      break;
    }
  throw std::invalid_argument(std::to_string(n) + " joint values, expected " + std::to_string(want) + " (" +
                              per + ")");
}

constexpr double kDeg = std::numbers::pi / 180.0;

std::string shown(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

Eigen::Isometry3d joint_motion(const Joint& joint, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::Revolute)
    m.rotate(Eigen::AngleAxisd(q, joint.axis));
  else
    m.translate(q * joint.axis);
  return m;
}

std::size_t pose_size(const Scene& scene) {
  std::size_t n = 0;
  for (const Joint& j : scene.joints) n += j.follows == 0 ? 1 : 0;
  return n;
}

std::vector<std::size_t> pose_joints(const Scene& scene) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < scene.joints.size(); ++k)
    if (scene.joints[k].follows == 0) out.push_back(k);
  return out;
}

std::vector<JointType> pose_joint_types(const Scene& scene) {
  std::vector<JointType> out;
  for (const Joint& j : scene.joints)
    if (j.follows == 0) out.push_back(j.type);
  return out;
}

Eigen::VectorXd joint_values(const Scene& scene, const Pose& pose) {
  check_size(scene, static_cast<std::size_t>(pose.size()));
  Eigen::VectorXd q(static_cast<Eigen::Index>(scene.joints.size()));
  Eigen::Index next = 0;
  for (std::size_t k = 0; k < scene.joints.size(); ++k) {
    const Joint& j = scene.joints[k];
    if (j.follows == 0) {
      q[static_cast<Eigen::Index>(k)] = pose[next++];
      continue;
    }
    if (j.follows < 1 || static_cast<std::size_t>(j.follows) > k ||
        scene.joints[static_cast<std::size_t>(j.follows) - 1].follows != 0)
      throw std::invalid_argument("joint " + std::to_string(k + 1) + " follows joint " +
                                  std::to_string(j.follows) + ", expected an earlier independent joint");
    q[static_cast<Eigen::Index>(k)] = j.times * q[j.follows - 1] + j.plus;
  }
  return q;
}

std::vector<Eigen::Isometry3d> body_frames(const Scene& scene, const Pose& pose) {
  const Eigen::VectorXd q = joint_values(scene, pose);
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(scene.joints.size() + 1);
  frames.push_back(Eigen::Isometry3d::Identity());
  for (std::size_t k = 0; k < scene.joints.size(); ++k) {
    const Joint& j = scene.joints[k];
    if (j.parent < 0 || static_cast<std::size_t>(j.parent) > k)
      throw std::invalid_argument("joint " + std::to_string(k + 1) + " hangs on body " +
                                  std::to_string(j.parent) + ", expected a body from 0 to " +
                                  std::to_string(k));
    // frames may reallocate on push_back: compose before appending.
    const Eigen::Isometry3d m = frames[static_cast<std::size_t>(j.parent)] * j.offset *
                                joint_motion(j, q[static_cast<Eigen::Index>(k)]);
    frames.push_back(m);
  }
  return frames;
}

std::vector<Eigen::Isometry3d> viewer_body_poses(const Scene& scene, const Pose& pose) {
  std::vector<Eigen::Isometry3d> frames = body_frames(scene, pose);
  for (Eigen::Isometry3d& f : frames) f = scene.system * f;
  return frames;
}

Eigen::Vector3d probe_coordinates(const std::vector<Eigen::Isometry3d>& frames, const Probe& probe) {
  const auto& body = frames.at(static_cast<std::size_t>(probe.body));
  const auto& refer = frames.at(static_cast<std::size_t>(probe.refer));
  return refer.inverse() * (body * probe.local.translation());
}

std::vector<Eigen::Vector3d> probe_coordinates(const Scene& scene, const Pose& pose) {
  const auto frames = body_frames(scene, pose);
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : scene.probes) out.push_back(probe_coordinates(frames, p));
  return out;
}

Pose initial_pose(const Scene& scene) {
  const std::vector<std::size_t> index = pose_joints(scene);
  Pose q(static_cast<Eigen::Index>(index.size()));
  for (std::size_t i = 0; i < index.size(); ++i) q[static_cast<Eigen::Index>(i)] = scene.joints[index[i]].initial;
  return q;
}

Pose pose_from_script_units(const Scene& scene, const std::vector<double>& values) {
  check_size(scene, values.size());
  const std::vector<std::size_t> index = pose_joints(scene);
  Pose q(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    q[static_cast<Eigen::Index>(i)] =
        values[i] * (scene.joints[index[i]].type == JointType::Revolute ? kDeg : 1.0);
  return q;
}

std::vector<std::string> limit_violations(const Scene& scene, const Pose& pose) {
  check_size(scene, static_cast<std::size_t>(pose.size()));
  const std::vector<std::size_t> index = pose_joints(scene);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < index.size(); ++i) {
    const Joint& j = scene.joints[index[i]];
    const double q = pose[static_cast<Eigen::Index>(i)];
    // A value at the limit computed another way (115 deg vs 11.5/18 pi rad) may differ
    // in the last bits; only a real excess is reported.
    if (j.limit <= 0.0 || std::abs(q) <= j.limit * (1.0 + 1e-12)) continue;
    const bool rev = j.type == JointType::Revolute;
    const double unit = rev ? kDeg : 1.0;
    const char* u = rev ? " deg" : " mm";
    out.push_back("joint " + std::to_string(j.index) + " at " + shown(q / unit) + u +
                  " is beyond its limit of +-" + shown(j.limit / unit) + u);
  }
  return out;
}

}  // namespace bondsim::visual
