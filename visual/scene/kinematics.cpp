#include "visual/scene/kinematics.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace bondsim::visual {

namespace {

void check_size(const Scene& scene, std::size_t n) {
  if (n != scene.joints.size())
    throw std::invalid_argument(std::to_string(n) + " joint values, expected " +
                                std::to_string(scene.joints.size()) + " (one per joint of " +
                                scene.system_name + ")");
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

std::vector<Eigen::Isometry3d> body_frames(const Scene& scene, const Pose& pose) {
  check_size(scene, static_cast<std::size_t>(pose.size()));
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
                                joint_motion(j, pose[static_cast<Eigen::Index>(k)]);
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
  Pose q(static_cast<Eigen::Index>(scene.joints.size()));
  for (std::size_t k = 0; k < scene.joints.size(); ++k)
    q[static_cast<Eigen::Index>(k)] = scene.joints[k].initial;
  return q;
}

Pose pose_from_script_units(const Scene& scene, const std::vector<double>& values) {
  check_size(scene, values.size());
  Pose q(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
    q[static_cast<Eigen::Index>(k)] =
        values[k] * (scene.joints[k].type == JointType::Revolute ? kDeg : 1.0);
  return q;
}

std::vector<std::string> limit_violations(const Scene& scene, const Pose& pose) {
  check_size(scene, static_cast<std::size_t>(pose.size()));
  std::vector<std::string> out;
  for (std::size_t k = 0; k < scene.joints.size(); ++k) {
    const Joint& j = scene.joints[k];
    const double q = pose[static_cast<Eigen::Index>(k)];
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
