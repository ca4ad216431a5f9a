// tests/engine/models/scotch_yoke.bgm: an MTF modulated by a state (the crank angle,
// an integral of the crank's flow) drives a slider: v = r W cos(W t), and the crank
// torque is r cos(th) (M v' + c v).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(ScotchYoke, ModulatedTransformerFollowsTheCrankAngle) {
  const EngineRun r = run_model("scotch_yoke.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double W = 2.0, rr = 0.3, M = 1.5, c = 0.4;
  auto v = [&](double t) { return rr * W * std::cos(W * t); };
  auto dv = [&](double t) { return -rr * W * W * std::sin(W * t); };
  auto tau = [&](double t) { return rr * std::cos(W * t) * (M * dv(t) + c * v(t)); };
  // th is integrated (exactly here: its rate is constant); v and tau depend on it and on
  // the dictated slider momentum (index 2 with a time-varying modulus): measured 2.7e-9
  // and 3e-10.
  EXPECT_LT(max_error(r.rec, "th_rad", [&](double t) { return W * t; }), 1e-8);
  EXPECT_LT(max_error(r.rec, "v_mps", v), 1e-7);
  EXPECT_LT(max_error(r.rec, "tau_Nm", tau), 1e-7);
  EXPECT_GT(r.analysis.differentiated, 0u);
}
