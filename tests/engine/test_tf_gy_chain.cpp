// tests/engine/models/tf_gy_chain.bgm: an effort source through TF (m1), GY (r), TF (m2)
// onto a mass with a damper.  Through the gyrator the source's effort fixes the
// mass's velocity, v = e0 m2 / (m1 r), and the source's flow follows from the load:
// src.f = m2 (M v' + c v) / (m1 r).  Power is conserved along the chain.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(TfGyChain, VelocityAndSourceFlowMatchTheChainAlgebra) {
  const EngineRun r = run_model("tf_gy_chain.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double E = 2.0, w = 1.5, m1 = 0.5, m2 = 4.0, gr = 2.5, M = 3.0, c = 0.7;
  const double K = m2 / (m1 * gr);
  auto v = [&](double t) { return K * E * std::sin(w * t); };
  auto dv = [&](double t) { return K * E * w * std::cos(w * t); };
  auto src_f = [&](double t) { return m2 * (M * dv(t) + c * v(t)) / (m1 * gr); };
  // The mass's momentum is dictated (index 2): it is integrated from the differentiated
  // chain relation, so v carries IDA's global error, measured 5.6e-8 on an amplitude of
  // 6.4 m/s; src.f (algebraic in v and v') 1.3e-7, gy.p1.e 3.5e-8.  Bounds ~5x above.
  EXPECT_LT(max_error(r.rec, "v_mps", v), 3e-7);
  EXPECT_LT(max_error(r.rec, "src_f", src_f), 1e-6);
  EXPECT_LT(max_error(r.rec, "gy_p1_e", [&](double t) { return gr * v(t) / m2; }), 2e-7);
  // TF and GY conserve power exactly in the equations.  At the output times the two
  // sides are computed along different paths (the load's through der(v) read from
  // IDA's interpolating polynomial between steps), and index reduction lets the mass's
  // velocity drift from the chain's dictated flow (the next test), so they agree to
  // the interpolation error plus that drift: measured 4e-7 W on powers of 200 W (2e-9
  // relative).
  double worst = 0;
  for (std::size_t i = 0; i < r.rec.t.size(); ++i)
    worst = std::max(worst, std::fabs(r.rec.at(i, "P_src_W") - r.rec.at(i, "P_load_W")));
  EXPECT_LT(worst, 2e-6);
  EXPECT_GT(r.analysis.differentiated, 0u);
}

TEST(TfGyChain, PowerMismatchIsTheDriftOfTheDroppedConstraint) {
  // Why the two powers above differ at all: index reduction integrates the derivative of
  // tf2's flow law p2.f = m2 p1.f and drops the law itself (docs/solver.md, Index
  // reduction), so the mass's integrated velocity j.f drifts from the chain's dictated
  // flow by that constraint's residual.  Since TF and GY conserve power in the
  // equations, P_src - P_load = e_load (f_chain - j.f) with e_load = mass.e + damper.e:
  // with every row a converged step (no interpolation error), the mismatch must be
  // bounded by |e_load| times the drift the simulator measures at the end of every step
  // (measured: mismatch 1.8e-7 W = 29.1 N x 6.2e-9 m/s).  A TF or GY that did not
  // conserve power would break this by orders of magnitude (a 1e-6 relative error in a
  // modulus gives 2e-4 W).
  const EngineRun r = run_model("tf_gy_chain.bgm", true);
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  EXPECT_NE(r.stats.drift_constraint.find("tf2 (TF): p2.f = m * p1.f"), std::string::npos)
      << r.stats.drift_constraint;
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double v = r.rec.at(i, "v_mps"), p_load = r.rec.at(i, "P_load_W");
    if (std::fabs(v) < 1e-3) continue;  // e_load = P_load / v is ill-defined near v = 0
    const double e_load = p_load / v;
    // 1e-12 relative: the rounding of the two products.
    EXPECT_LE(std::fabs(r.rec.at(i, "P_src_W") - p_load),
              std::fabs(e_load) * r.stats.constraint_drift + 1e-12 * std::fabs(p_load))
        << "t = " << r.rec.t[i];
  }
  // Rows are steps: at least one step per output interval.
  EXPECT_GE(r.stats.steps, static_cast<long>(r.rec.t.size()) - 1);
}
