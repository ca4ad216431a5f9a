// models/abb_irb1600.bgm run at its own default tolerances over the whole 25 s, against
// independent references: the paper's DH kinematics (tests/support/irb1600_dh.h) for
// the tip and the joint angles, and a recursive Newton-Euler written separately
// (tests/support/rigid_chain.h, irb1600_chain.h) from the same inertias, read back
// from the model's rigid_body annotations, for the drive torques.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/multibody/multibody_run.h"
#include "tests/support/irb1600_chain.h"
#include "tests/support/irb1600_dh.h"

namespace bt = bondsim::testing;

namespace {

// One run per test process (gtest_discover_tests runs each test in its own process).
const bt::MultibodyRun& irb_run() {
  static const bt::MultibodyRun run = bt::run_multibody_model("models/abb_irb1600.bgm", {}, -1.0, /*project_steps=*/true);
  return run;
}

bt::RevoluteChain chain_from_annotations(const bt::MultibodyRun& run) {
  bt::RevoluteChain chain = bt::irb1600_chain();
  int links = 0;
  for (const auto& b : run.bodies) {
    if (b.joint == 0) continue;
    // The reference's gravity is the model's own (one field per body; all the same).
    chain.gravity = b.gravity_mps2;
    bt::irb1600_set_link(chain, b.joint, b.mass_kg, b.com_m, b.inertia_kgm2);
    ++links;
  }
  EXPECT_EQ(links, 6);
  return chain;
}

}  // namespace

TEST(Irb1600Model, RunsTheWholeMotionWithItsDefaults) {
  const auto& run = irb_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  ASSERT_FALSE(run.t.empty());
  EXPECT_DOUBLE_EQ(run.t.back(), 25.0);
  EXPECT_EQ(run.t.size(), 25001u);  // every 1 ms
  for (const auto& w : run.warnings) ADD_FAILURE() << "warning: " << w;
}

TEST(Irb1600Model, TipFollowsTheDhSolutionWithinAMicrometre) {
  const auto& run = irb_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  double worst = 0.0, worst_t = 0.0, worst_q = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double t = run.t[k];
    const Eigen::Vector3d dh = bt::irb1600_tip(bt::irb1600_eq3_angles(t));  // mm
    const Eigen::Vector3d tip(run.at(k, "tip_x_mm"), run.at(k, "tip_y_mm"), run.at(k, "tip_z_mm"));
    const double d = (tip - dh).norm() * 1e-3;  // m
    if (d > worst) worst = d, worst_t = t;
    for (int i = 1; i <= 6; ++i)
      worst_q = std::max(worst_q, std::fabs(run.at(k, "q" + std::to_string(i) + "_rad") - bt::irb1600_eq3_angle(i, t)));
  }
  std::printf("IRB 1600: max tip deviation from DH %.3e m (t = %.3f s), max joint angle error %.3e rad\n", worst,
              worst_t, worst_q);
  // The paper's bound (its Fig. 12a): positions are integrated from the velocities, so
  // this measures the integration, not the kinematics.  The joints' position level
  // (RevolutePosition) and R's orthonormality are invariants the solver projects onto
  // after every step: measured 2.0e-11 m (2.1e-7 m with --projection off), bound 1e-10
  // (~5x; the issue asked for 1e-8).
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(worst, 1e-10);
  // The joint angles integrate the prescribed rates alone: far more accurate, measured
  // 6.6e-12 rad.  Bound: ~5x that.
  EXPECT_LE(worst_q, 3e-11);
}

TEST(Irb1600Model, StartsAndEndsAtThePapersTipPositions) {
  const auto& run = irb_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  // Start: the initial state itself (the zero pose), exact up to rounding.
  EXPECT_NEAR(run.at(0, "tip_x_mm"), 815.0, 1e-9);
  EXPECT_NEAR(run.at(0, "tip_y_mm"), 0.0, 1e-9);
  EXPECT_NEAR(run.at(0, "tip_z_mm"), 961.5, 1e-9);
  // End (t = 25 s: theta1 = theta4 = theta6 = -180, theta2 = -60, theta3 = -40,
  // theta5 = -115 deg): the paper gives three decimals (+-5e-4 mm), and the run may be
  // 1e-6 m = 1e-3 mm off the exact pose.
  const std::size_t last = run.t.size() - 1;
  EXPECT_NEAR(run.at(last, "tip_x_mm"), 302.766, 1.5e-3);
  EXPECT_NEAR(run.at(last, "tip_y_mm"), 0.0, 1.5e-3);
  EXPECT_NEAR(run.at(last, "tip_z_mm"), 1298.061, 1.5e-3);
  const double deg = std::numbers::pi / 180.0;
  const double end_deg[6] = {-180, -60, -40, -180, -115, -180};
  // The angles: to the bound of TipFollowsTheDhSolutionWithinAMicrometre (measured 6.6e-12 rad).
  for (int i = 1; i <= 6; ++i)
    EXPECT_NEAR(run.at(last, "q" + std::to_string(i) + "_rad"), end_deg[i - 1] * deg, 3e-11) << "joint " << i;
}

TEST(Irb1600Model, DriveTorquesMatchAnIndependentNewtonEuler) {
  const auto& run = irb_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  const bt::RevoluteChain chain = chain_from_annotations(run);
  double err[6] = {0}, peak_tau[6] = {0}, peak_moment[6] = {0}, peak_all = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double t = run.t[k];
    const Eigen::VectorXd q = bt::irb1600_eq3_q(t), qd = bt::irb1600_eq3_qd(t), qdd = bt::irb1600_eq3_qdd(t);
    const bt::JointWrenches w = bt::rne_wrenches(chain, q, qd, qdd);
    const Eigen::VectorXd tau = bt::rne_torques(chain, q, qd, qdd);
    for (int i = 0; i < 6; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double model = run.at(k, "tau" + std::to_string(i + 1) + "_Nm");
      err[i] = std::max(err[i], std::fabs(model - tau[i]));
      peak_tau[i] = std::max(peak_tau[i], std::fabs(tau[i]));
      peak_moment[i] = std::max(peak_moment[i], w.moment[u].norm());
      peak_all = std::max(peak_all, std::fabs(tau[i]));
    }
  }
  // "Relative" defined per joint: the largest difference over the run divided by the
  // peak magnitude of the whole moment (3-vector) that joint transmits, from the
  // reference.  The drive torque is that moment's component along the joint axis, and
  // its numerical error scales with the whole moment (the integrated orientations
  // drift, up to ~3e-7 here, and turn it), not with the axial part, which can be nearly
  // zero: joint 6 turns an almost axisymmetric 0.12 kg flange (peak torque ~1e-4 N m
  // against a ~0.07 N m bending moment).  The difference relative to each torque's own
  // peak is printed too.  Measured: the largest ratio to the moment is 2.2e-7 (joint 6;
  // the others 6e-10 .. 7e-8), so 1e-6 is ~5x; the largest difference, 6.1e-7 N m, is
  // 2.2e-9 of the largest drive torque of the robot (272 N m), bounded at 1e-8 (~5x).
  double worst_all = 0.0;
  for (int i = 0; i < 6; ++i) {
    std::printf("tau%d: max |model - RNE| %.3e N m; peak |tau| %.4g N m (ratio %.2e); peak |moment| %.4g N m "
                "(ratio %.2e)\n",
                i + 1, err[i], peak_tau[i], err[i] / peak_tau[i], peak_moment[i], err[i] / peak_moment[i]);
    EXPECT_LE(err[i], 1e-6 * peak_moment[i]) << "joint " << i + 1;
    worst_all = std::max(worst_all, err[i]);
  }
  EXPECT_LE(worst_all, 1e-8 * peak_all);
}

TEST(Irb1600Model, OrientationsStayOrthonormal) {
  const auto& run = irb_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  EXPECT_EQ(run.rotating_bodies, 6u);
  std::printf("IRB 1600: orientation drift max |R^T R - I| = %.3e over 25 s (6 links)\n", run.orthonormality_drift);
  // The drift covers every link at every output row, each one finite.
  EXPECT_EQ(run.rotations_measured, 6u * run.t.size());
  // R' = R skew(w) keeps R^T R = I exactly, the integration only to its accuracy
  // (1.97e-7 over 25 s with --projection off).  Projected after every step (RevolutePosition's
  // invariants): at the step ends the largest residual of any constraint is at most atol
  // (1e-10; the projection starts there and goes to 0.1 atol), measured 1.0e-10, bound
  // 2e-10.  The rows between step ends come from the step's interpolant, which leaves
  // the rotations by its own error: measured 1.95e-10, bound 1e-9.
  EXPECT_LE(run.stats.constraint_drift, 2e-10) << run.stats.drift_constraint;
  EXPECT_LE(run.orthonormality_drift, 1e-9);
}
