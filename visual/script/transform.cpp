#include "visual/script/transform.h"

#include <numbers>

namespace bondsim::visual {

Eigen::Matrix3d euler_zyz(double alpha, double beta, double gamma) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(alpha, Vector3d::UnitZ()) * AngleAxisd(beta, Vector3d::UnitY()) *
          AngleAxisd(gamma, Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Isometry3d evaluate_transform(const ast::Transform& transform) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (const auto& step : transform.steps) {
    if (step.kind == ast::TransformStep::Kind::Shift) {
      T.translate(step.values);
    } else {
      T.rotate(euler_zyz(step.values[0] * kDeg, step.values[1] * kDeg, step.values[2] * kDeg));
    }
  }
  return T;
}

}  // namespace bondsim::visual
