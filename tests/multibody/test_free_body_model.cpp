// models/examples/free_body.bgm: a torque-free body spinning near its intermediate axis,
// against the RK4 solution of Euler's equations (tests/support/free_rigid_body.h), with
// energy and angular momentum conserved and the flips of the intermediate-axis spin.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/multibody/multibody_run.h"
#include "tests/support/free_rigid_body.h"
#include "tests/support/ode_rk4.h"

namespace bt = bondsim::testing;

namespace {
const bt::MultibodyRun& free_body_run() {
  static const bt::MultibodyRun run = bt::run_multibody_model("models/examples/free_body.bgm");
  return run;
}
}  // namespace

TEST(FreeBodyModel, AngularVelocityFollowsEulersEquations) {
  const auto& run = free_body_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  for (const auto& w : run.warnings) ADD_FAILURE() << "warning: " << w;
  bt::FreeRigidBody ref;
  ref.inertia = Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal();
  const bt::OdeState y0 = bt::FreeRigidBody::pack({0.01, 2.0, 0.01}, Eigen::Matrix3d::Identity());
  // RK4 at 1e-3 s steps and 5e-4 s steps, sampled at the model's 0.01 s outputs; the
  // finer one is the reference, their difference/15 its error (asserted tiny).
  std::vector<Eigen::Vector3d> coarse, fine;
  const std::size_t n = run.t.size() - 1;
  const double dt = run.t[1] - run.t[0];
  bt::rk4_sample(ref.rhs(), 0.0, y0, dt, n, 10, [&](double, const bt::OdeState& y) { coarse.push_back(bt::FreeRigidBody::omega(y)); });
  bt::rk4_sample(ref.rhs(), 0.0, y0, dt, n, 20, [&](double, const bt::OdeState& y) { fine.push_back(bt::FreeRigidBody::omega(y)); });
  double worst = 0.0, ref_err = 0.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const Eigen::Vector3d w(run.at(k, "w1_radps"), run.at(k, "w2_radps"), run.at(k, "w3_radps"));
    worst = std::max(worst, (w - fine[k]).lpNorm<Eigen::Infinity>());
    ref_err = std::max(ref_err, (fine[k] - coarse[k]).lpNorm<Eigen::Infinity>() / 15.0);
  }
  std::printf("free body: max |w - w_ref| %.3e rad/s over 20 s (reference error %.1e)\n", worst, ref_err);
  ASSERT_LT(ref_err, 1e-9);
  // Near the separatrix every flip amplifies a difference in phase, so the engine's
  // ~1e-10 relative errors grow over the flips (measured ~1e-9); 1e-7 rad/s on a 2 rad/s
  // spin pins each flip's time to ~1e-7 s and fails for any wrong gyroscopic term.
  EXPECT_LE(worst, 1e-7);
}

TEST(FreeBodyModel, EnergyAndAngularMomentumAreConserved) {
  const auto& run = free_body_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  const double E0 = run.at(0, "energy_J");
  const Eigen::Vector3d L0(run.at(0, "Lx_Nms"), run.at(0, "Ly_Nms"), run.at(0, "Lz_Nms"));
  double dE = 0.0, dL = 0.0, dx = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    dE = std::max(dE, std::fabs(run.at(k, "energy_J") - E0));
    const Eigen::Vector3d L(run.at(k, "Lx_Nms"), run.at(k, "Ly_Nms"), run.at(k, "Lz_Nms"));
    dL = std::max(dL, (L - L0).norm());
    // No force: the centre of mass moves uniformly, 0.1 m/s along x.  Its position is
    // r' = R v with the body-frame v, so it carries R's drift (below) times 2 m of travel.
    dx = std::max(dx, std::fabs(run.at(k, "x_m") - 0.1 * run.t[k]));
  }
  std::printf("free body: energy drift %.3e J of %.3f J, world angular momentum drift %.3e N m s of %.3f, "
              "orientation drift %.3e\n", dE, E0, dL, L0.norm(), run.orthonormality_drift);
  // RK-free invariants of the exact motion; the BDF keeps them to its tolerance
  // (rtol 1e-10) times the number of flips' worth of steps: 1e-8 relative is generous.
  EXPECT_LE(dE, 1e-8 * E0);
  EXPECT_LE(dL, 1e-8 * L0.norm());
  EXPECT_LE(run.orthonormality_drift, 1e-7);
  EXPECT_LE(dx, 2.0 * run.orthonormality_drift + 1e-9);
}

TEST(FreeBodyModel, IntermediateAxisSpinFlips) {
  const auto& run = free_body_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  int flips = 0;
  for (std::size_t k = 1; k < run.t.size(); ++k)
    if (run.at(k, "w2_radps") * run.at(k - 1, "w2_radps") < 0.0) ++flips;
  std::printf("free body: the intermediate-axis spin reversed %d times in 20 s\n", flips);
  EXPECT_GE(flips, 2);
}
