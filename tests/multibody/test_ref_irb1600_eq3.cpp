// The paper's drive motion, Eq. 3 (tests/support/irb1600_chain.h): q, qd, qdd are each
// other's derivatives, start at q = 0 and end at the paper's final joint angles.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/irb1600_chain.h"
#include "tests/support/irb1600_dh.h"

namespace bt = bondsim::testing;

TEST(ReferenceIrb1600Eq3, DerivativesAreConsistent) {
  const double h = 1e-5;
  for (int i = 1; i <= 6; ++i) {
    for (double t = 0.0; t <= 25.0; t += 0.37) {
      // Central differences: truncation h^2/6 |q'''| <= 2e-11 (|q'''| <= pi^4/1000 * pi),
      // rounding eps * |q| / h <= 1e-10.
      const double dq = (bt::irb1600_eq3_q(i, t + h) - bt::irb1600_eq3_q(i, t - h)) / (2.0 * h);
      const double dqd = (bt::irb1600_eq3_qd(i, t + h) - bt::irb1600_eq3_qd(i, t - h)) / (2.0 * h);
      EXPECT_NEAR(dq, bt::irb1600_eq3_qd(i, t), 1e-9) << "joint " << i << " t " << t;
      EXPECT_NEAR(dqd, bt::irb1600_eq3_qdd(i, t), 1e-9) << "joint " << i << " t " << t;
    }
  }
}

TEST(ReferenceIrb1600Eq3, StartsAtZeroAndEndsAtThePapersPose) {
  const double deg = std::numbers::pi / 180.0;
  const double end[6] = {-180 * deg, -60 * deg, -40 * deg, -180 * deg, -115 * deg, -180 * deg};
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(bt::irb1600_eq3_q(i, 0.0), 0.0);
    EXPECT_NEAR(bt::irb1600_eq3_q(i, 25.0), end[i - 1], 1e-14) << "joint " << i;
    // Eq. 3 as printed: omega_i = -a_i pi^2/10 cos(pi t/10).
    EXPECT_NEAR(bt::irb1600_eq3_qd(i, 0.0), -bt::kIrb1600Eq3Amplitude[static_cast<std::size_t>(i - 1)] *
                                                std::numbers::pi * std::numbers::pi / 10.0,
                1e-15);
  }
}

TEST(ReferenceIrb1600Eq3, AgreesWithTheDhHeaderAndItsKinematics) {
  // tests/support/irb1600_dh.h (written independently for the visualizer) has the same
  // motion and the paper's DH chain (Eq. 1-2); the dynamics' chain (Table 4 axes and
  // offsets) must put the flange at the same place along the whole motion.
  const bt::RevoluteChain chain = bt::irb1600_chain();
  for (double t = 0.0; t <= 25.0; t += 0.25) {
    for (int i = 1; i <= 6; ++i) {
      EXPECT_NEAR(bt::irb1600_eq3_q(i, t), bt::irb1600_eq3_angle(i, t), 1e-15);
      EXPECT_NEAR(bt::irb1600_eq3_qd(i, t), bt::irb1600_eq3_omega(i, t), 1e-15);
    }
    const Eigen::Vector3d dh = bt::irb1600_tip(bt::irb1600_eq3_angles(t)) * 1e-3;  // mm -> m
    const Eigen::Vector3d flange = bt::irb1600_flange(chain, bt::irb1600_eq3_q(t));
    // Two products of six rotations on O(1) m lengths: rounding only.
    EXPECT_LT((dh - flange).norm(), 1e-14) << "t = " << t;
  }
}
