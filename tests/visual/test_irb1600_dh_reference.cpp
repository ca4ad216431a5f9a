// The independent DH reference itself (tests/support/irb1600_dh.h): Eq. 1's matrices as
// printed agree with the generic DH formula on Table 3's rows; the known poses; Eq. 3's
// angle is the integral of its angular velocity and reaches the paper's final pose.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/LU>

#include "tests/support/irb1600_dh.h"

namespace bt = bondsim::testing;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(Irb1600DhReference, Eq1MatchesTheGenericDhFormulaOnTable3) {
  std::mt19937 rng(1600);
  std::uniform_real_distribution<double> angle(-2 * std::numbers::pi, 2 * std::numbers::pi);
  for (int trial = 0; trial < 200; ++trial) {
    for (int i = 1; i <= 6; ++i) {
      const double th = angle(rng);
      const Eigen::Matrix4d lit = bt::irb1600_a_eq1(i, th);
      const Eigen::Matrix4d gen = bt::irb1600_a_from_table(i, th);
      // Entries are sin/cos (|.| <= 1) and lengths up to 600 mm times them; cos(pi/2)
      // is 6e-17 rather than 0, so the difference is rounding: 1e-12 mm bounds 600 * 1e-15.
      EXPECT_LT((lit - gen).cwiseAbs().maxCoeff(), 1e-12) << "A" << i << " theta " << th;
      const Eigen::Matrix3d R = lit.block<3, 3>(0, 0);
      EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
  }
}

TEST(Irb1600DhReference, KnownPoses) {
  // Zero pose: 150 + 600 + 65 forward, 486.5 + 475 up (Fig. 9).
  const Eigen::Vector3d p0 = bt::irb1600_tip({0, 0, 0, 0, 0, 0});
  EXPECT_NEAR((p0 - Eigen::Vector3d(815, 0, 961.5)).norm(), 0.0, 1e-12);
  // The paper's final pose (RobotStudio check, Fig. 12b): (302.766, 0, 1298.061) mm,
  // given to 3 decimals, hence 5e-4.
  const Eigen::Vector3d pe =
      bt::irb1600_tip({-180 * kDeg, -60 * kDeg, -40 * kDeg, -180 * kDeg, -115 * kDeg, -180 * kDeg});
  EXPECT_NEAR(pe.x(), 302.766, 5e-4);
  EXPECT_NEAR(pe.y(), 0.0, 1e-9);
  EXPECT_NEAR(pe.z(), 1298.061, 5e-4);
}

TEST(Irb1600DhReference, Eq3AngleIntegratesOmegaFromZero) {
  const double h = 1e-4;
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(bt::irb1600_eq3_angle(i, 0.0), 0.0);
    for (double t = 0.0; t <= 25.0; t += 0.25) {
      // Central difference: truncation h^2/6 |q'''| <= 1e-8 * pi^4/1000 ~ 1e-9, rounding
      // eps |q| / h ~ 1e-11; 1e-8 rad/s leaves margin.
      const double dq = (bt::irb1600_eq3_angle(i, t + h) - bt::irb1600_eq3_angle(i, t - h)) / (2 * h);
      EXPECT_NEAR(dq, bt::irb1600_eq3_omega(i, t), 1e-8) << "joint " << i << " t " << t;
    }
  }
  const auto end = bt::irb1600_eq3_angles(25.0);
  const double expected[6] = {-180, -60, -40, -180, -115, -180};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(end[k], expected[k] * kDeg, 1e-14) << k;
}
