#include "bondsim/importers/urdf/rotations.h"

#include <cmath>
#include <numbers>

namespace bondsim::importers::urdf {

Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d zyz_euler_degrees(const Eigen::Matrix3d& R) {
  constexpr double deg = 180.0 / std::numbers::pi;
  const double s = std::hypot(R(0, 2), R(1, 2));
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
  if (s > 1e-12) {
    beta = std::atan2(s, R(2, 2));
    alpha = std::atan2(R(1, 2), R(0, 2));
    gamma = std::atan2(R(2, 1), -R(2, 0));
  } else if (R(2, 2) > 0.0) {
    // beta = 0: only alpha + gamma is defined; take gamma = 0.
    alpha = std::atan2(R(1, 0), R(0, 0));
  } else {
    // beta = 180 deg: R = Rz(alpha) diag(-1, 1, -1) with gamma = 0.
    beta = std::numbers::pi;
    alpha = std::atan2(-R(1, 0), -R(0, 0));
  }
  return {alpha * deg, beta * deg, gamma * deg};
}

Eigen::Matrix3d rotation_z_to(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d a = axis.normalized();
  if ((a - z).norm() < 1e-15) return Eigen::Matrix3d::Identity();
  if ((a + z).norm() < 1e-15) return Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Quaterniond::FromTwoVectors(z, a).toRotationMatrix();
}

}  // namespace bondsim::importers::urdf
