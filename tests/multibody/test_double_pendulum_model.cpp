// models/examples/double_pendulum.bgm (two 3D rigid bodies, two revolute joints) against
// the double pendulum in generalized coordinates (Lagrange, tests/support/
// double_pendulum.h) integrated by RK4 with a Richardson error estimate.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/multibody/multibody_run.h"
#include "tests/support/double_pendulum.h"
#include "tests/support/ode_rk4.h"

namespace bt = bondsim::testing;

TEST(DoublePendulumModel, FollowsTheLagrangeSolution) {
  const bt::MultibodyRun run = bt::run_multibody_model("models/examples/double_pendulum.bgm");
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  for (const auto& w : run.warnings) ADD_FAILURE() << "warning: " << w;
  bt::DoublePendulum ref;  // 1 kg, 1 m rods: lc = 0.5 m, Izz = 1/12 kg m^2, g = 9.81
  bt::OdeState y0 = bt::OdeState::Zero(4);
  std::vector<Eigen::Vector2d> coarse, fine;
  const std::size_t n = run.t.size() - 1;
  const double dt = run.t[1] - run.t[0];
  bt::rk4_sample(ref.rhs(), 0.0, y0, dt, n, 5, [&](double, const bt::OdeState& y) { coarse.emplace_back(y[0], y[1]); });
  bt::rk4_sample(ref.rhs(), 0.0, y0, dt, n, 10, [&](double, const bt::OdeState& y) { fine.emplace_back(y[0], y[1]); });
  double worst = 0.0, ref_err = 0.0, dE = 0.0;
  const double E0 = run.at(0, "energy_J");
  for (std::size_t k = 0; k <= n; ++k) {
    const Eigen::Vector2d q(run.at(k, "q1_rad"), run.at(k, "q2_rad"));
    worst = std::max(worst, (q - fine[k]).lpNorm<Eigen::Infinity>());
    ref_err = std::max(ref_err, (fine[k] - coarse[k]).lpNorm<Eigen::Infinity>() / 15.0);
    dE = std::max(dE, std::fabs(run.at(k, "energy_J") - E0));
    // The tip from the joint angles (Lagrange's coordinates) and from the integrated bodies.
    const Eigen::Vector2d tip = ref.point_on_link2(q, 1.0);
    EXPECT_NEAR(run.at(k, "tip_x_m"), tip.x(), 1e-6) << "t = " << run.t[k];
    EXPECT_NEAR(run.at(k, "tip_y_m"), tip.y(), 1e-6) << "t = " << run.t[k];
  }
  std::printf("double pendulum: max joint angle difference %.3e rad over 3 s (reference error %.1e), energy "
              "drift %.3e J, orientation drift %.3e\n", worst, ref_err, dE, run.orthonormality_drift);
  ASSERT_LT(ref_err, 1e-9);
  // A chaotic fall (both rods horizontal at rest): differences grow roughly tenfold per
  // second, so the engine's ~1e-10 local errors reach ~1e-7 rad by 3 s; 1e-6 rad
  // leaves a margin and still fails for any modelling error (a wrong inertia or lever
  // arm shows within the first tenth of a second at 1e-3 rad).
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(dE, 1e-6);  // the energy the model computes from its own bodies
}
