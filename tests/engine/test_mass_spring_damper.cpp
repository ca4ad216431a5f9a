// tests/engine/models/msd_free.bgm and msd_forced.bgm against the closed-form solutions
// of m x'' + c x' + k x = F(t).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(MassSpringDamper, FreeOscillationMatchesTheExactSolution) {
  const EngineRun r = run_model("msd_free.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double m = 2.0, k = 50, c = 0.8, x0 = 0.1, v0 = 0.5;
  const double a = c / (2 * m), wd = std::sqrt(k / m - a * a);
  const double C2 = (v0 + a * x0) / wd;
  auto x = [&](double t) { return std::exp(-a * t) * (x0 * std::cos(wd * t) + C2 * std::sin(wd * t)); };
  auto v = [&](double t) {
    return std::exp(-a * t) * ((-a * x0 + wd * C2) * std::cos(wd * t) + (-a * C2 - wd * x0) * std::sin(wd * t));
  };
  ASSERT_EQ(r.rec.t.size(), 1001u);
  // rtol 1e-10 over 16 periods: IDA's global error, measured 9e-10 m and 4.6e-9 m/s
  // (the force, k x, 4.6e-8 N); the bounds are a decade above that and far below any
  // modelling error (a wrong sign or element law is an O(0.1) error).
  EXPECT_LT(max_error(r.rec, "x_m", x), 1e-8);
  EXPECT_LT(max_error(r.rec, "v_mps", v), 5e-8);
  EXPECT_LT(max_error(r.rec, "F_spring_N", [&](double t) { return k * x(t); }), 5e-7);
  // A bond graph of 9 unknowns becomes 2 states after aliases: no index reduction.
  EXPECT_EQ(r.analysis.differentiated, 0u);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MassSpringDamper, ForcedOscillationMatchesTransientPlusSteadyState) {
  const EngineRun r = run_model("msd_forced.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double m = 2.0, k = 50, c = 3, F0 = 10, W = 3;
  // Particular solution A sin Wt + B cos Wt, homogeneous part fitted to rest at t = 0.
  const double D = (k - m * W * W) * (k - m * W * W) + (c * W) * (c * W);
  const double A = F0 * (k - m * W * W) / D, B = -F0 * c * W / D;
  const double a = c / (2 * m), wd = std::sqrt(k / m - a * a);
  const double C1 = -B, C2 = (a * C1 - A * W) / wd;
  auto x = [&](double t) {
    return A * std::sin(W * t) + B * std::cos(W * t) +
           std::exp(-a * t) * (C1 * std::cos(wd * t) + C2 * std::sin(wd * t));
  };
  auto v = [&](double t) {
    return A * W * std::cos(W * t) - B * W * std::sin(W * t) +
           std::exp(-a * t) * ((-a * C1 + wd * C2) * std::cos(wd * t) + (-a * C2 - wd * C1) * std::sin(wd * t));
  };
  // rtol 1e-10: measured 5.1e-10 m, 2.6e-9 m/s and, for the source's power (its effort
  // times the common velocity), 2.1e-8 W.  Bounds: ~4x those.
  EXPECT_LT(max_error(r.rec, "x_m", x), 2e-9);
  EXPECT_LT(max_error(r.rec, "v_mps", v), 1e-8);
  EXPECT_LT(max_error(r.rec, "P_in_W", [&](double t) { return F0 * std::sin(W * t) * v(t); }), 1e-7);
}
