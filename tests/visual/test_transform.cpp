// Transforms: the ZYZ Euler rotation against matrices written out by hand, the order of
// steps, and the frames the paper's scripts describe (Fig. 5: x down, y right; the
// robot: z up).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "visual/script/parser.h"
#include "visual/script/transform.h"

namespace bv = bondsim::visual;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Rotations about z and y written out (right-handed, counter-clockwise seen from +axis).
Matrix3d rz(double a) {
  Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
Matrix3d ry(double a) {
  Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}

Eigen::Isometry3d system_transform(const std::string& script) {
  return bv::evaluate_transform(bv::parse_script_text(script, "t.scn").system.transform);
}

// Products of a few exact-ish trigonometric values: 1e-15 covers their rounding.
constexpr double kTol = 1e-15;

}  // namespace

TEST(Transform, EulerZyzIsRzRyRzAboutMovingAxes) {
  for (const auto& [a, b, c] : {std::tuple{10.0, 20.0, 30.0}, {-90.0, -90.0, 90.0}, {170.0, -5.0, 400.0}}) {
    const Matrix3d expected = rz(a * kDeg) * ry(b * kDeg) * rz(c * kDeg);
    EXPECT_TRUE(bv::euler_zyz(a * kDeg, b * kDeg, c * kDeg).isApprox(expected, 1e-14)) << a << b << c;
  }
}

TEST(Transform, StepsComposeInTheOrderWritten) {
  // Shift then turn: the origin moves by the shift in the parent's axes.
  const auto st = system_transform("Project P (shift x 10 euler 90 0 0);");
  EXPECT_TRUE(st.translation().isApprox(Vector3d(10, 0, 0), kTol));
  EXPECT_TRUE((st * Vector3d(1, 0, 0)).isApprox(Vector3d(10, 1, 0), kTol));
  // Turn then shift: the shift is along the turned x, i.e. the parent's y.
  const auto ts = system_transform("Project P (euler 90 0 0 shift x 10);");
  EXPECT_NEAR(ts.translation().x(), 0.0, 1e-14);
  EXPECT_NEAR(ts.translation().y(), 10.0, 1e-14);
  // No transform, or an empty one: identity.
  EXPECT_TRUE(system_transform("Project P;").isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(system_transform("Project P ();").isApprox(Eigen::Isometry3d::Identity()));
}

TEST(Transform, Table1FrameHasXDownYRightZOut) {
  // Viewer frame: x right, y up, z out of the screen (Fig. 5).
  const Matrix3d R = system_transform("Project P (euler -90.0 0.0 0.0);").linear();
  EXPECT_TRUE((R * Vector3d::UnitX()).isApprox(Vector3d(0, -1, 0), kTol));
  EXPECT_TRUE((R * Vector3d::UnitY()).isApprox(Vector3d(1, 0, 0), kTol));
  EXPECT_TRUE((R * Vector3d::UnitZ()).isApprox(Vector3d(0, 0, 1), kTol));
}

TEST(Transform, Table4RobotFrameHasZUpXRight) {
  const Matrix3d R = system_transform("Robot R (euler -90.0 -90.0 90.0);").linear();
  EXPECT_TRUE((R * Vector3d::UnitZ()).isApprox(Vector3d(0, 1, 0), kTol));   // up
  EXPECT_TRUE((R * Vector3d::UnitX()).isApprox(Vector3d(1, 0, 0), kTol));   // right
  EXPECT_TRUE((R * Vector3d::UnitY()).isApprox(Vector3d(0, 0, -1), kTol));  // into the screen
}

TEST(Transform, Table1PendulumRodRunsAlongPlusY) {
  // "T0000175 (euler -90 -90.0 0)": the cylinder's +z axis becomes +y, toward the probe at
  // (shift y 1000).
  const auto script = bv::parse_script_text(
      "Project P; cylinder R diameter 1 length 1; Set S add R (euler -90 -90.0 0);", "t.scn");
  const auto& set = std::get<bondsim::visual::ast::SetDecl>(script.statements.at(1));
  const Matrix3d R = bv::evaluate_transform(set.items.at(0).transform).linear();
  EXPECT_TRUE((R * Vector3d::UnitZ()).isApprox(Vector3d(0, 1, 0), kTol));
}
