#pragma once
// Homogeneous transforms written out entry by entry, for tests that compose a scene's
// frames by hand, independently of visual/script/transform.cpp and visual/scene/kinematics.
#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace bondsim::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 3) = x;
  m(1, 3) = y;
  m(2, 3) = z;
  return m;
}

// Right-handed rotations by angle a (rad) about the coordinate axes.
inline Eigen::Matrix4d rot_x(double a) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(1, 1) = std::cos(a), m(1, 2) = -std::sin(a);
  m(2, 1) = std::sin(a), m(2, 2) = std::cos(a);
  return m;
}
inline Eigen::Matrix4d rot_y(double a) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = std::cos(a), m(0, 2) = std::sin(a);
  m(2, 0) = -std::sin(a), m(2, 2) = std::cos(a);
  return m;
}
inline Eigen::Matrix4d rot_z(double a) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = std::cos(a), m(0, 1) = -std::sin(a);
  m(1, 0) = std::sin(a), m(1, 1) = std::cos(a);
  return m;
}

// ZYZ, in degrees, as the scripts' `euler`.
inline Eigen::Matrix4d euler(double a, double b, double c) {
  return rot_z(a * kDeg) * rot_y(b * kDeg) * rot_z(c * kDeg);
}

}  // namespace bondsim::testing
