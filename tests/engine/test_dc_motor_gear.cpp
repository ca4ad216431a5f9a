// tests/engine/models/dc_motor_gear.bgm: a DC motor through a gear onto a load inertia.
// The two inertias turn together, so the analysis must reduce the index; the motor
// speed is then the first-order response w = w_inf (1 - exp(-t / tau)) with the
// reflected inertia J = Jm + JL / n^2 and damping b = bm + bL / n^2.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(DcMotorGear, SpeedCurrentAndLoadTorqueFollowTheReflectedModel) {
  const EngineRun r = run_model("dc_motor_gear.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double V = 24, Ra = 1.2, k = 0.08, Jm = 2e-4, bm = 1e-5, n = 10, JL = 0.02, bL = 5e-4;
  const double J = Jm + JL / (n * n), b = bm + bL / (n * n);
  const double rate = (b + k * k / Ra) / J;
  const double w_inf = (k * V / Ra) / (b + k * k / Ra);
  auto w = [&](double t) { return w_inf * (1 - std::exp(-rate * t)); };
  auto dw = [&](double t) { return w_inf * rate * std::exp(-rate * t); };
  // Speeds of 290 rad/s at rtol 1e-10: measured 1.4e-7 rad/s (5e-10 relative), the
  // load 1.4e-8, the current (algebraic) 9e-9 A, the torque 3.7e-9 N m; bounds ~5x.
  EXPECT_LT(max_error(r.rec, "w_motor_radps", w), 1e-6);
  EXPECT_LT(max_error(r.rec, "w_load_radps", [&](double t) { return w(t) / n; }), 1e-7);
  EXPECT_LT(max_error(r.rec, "i_A", [&](double t) { return (V - k * w(t)) / Ra; }), 5e-8);
  EXPECT_LT(max_error(r.rec, "tau_load_Nm",
                      [&](double t) { return JL * dw(t) / n + bL * w(t) / n; }),
            2e-8);
  EXPECT_GT(r.analysis.differentiated, 0u);  // the dependent load inertia
  EXPECT_LT(r.stats.constraint_drift, 1e-9);
}
