// Higher-index systems run through index reduction and IDA (solve/ with dae/
// pantelides.h): an inertia driven by a flow source, a velocity-level constraint (as the
// multibody library writes joints) and the Cartesian pendulum (index 3), against
// analytic or independently integrated solutions; constraint drift is measured.
#include <gtest/gtest.h>

#include <cmath>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/solve/simulator.h"
#include "tests/dae/system_builder.h"
#include "tests/solve/recorder.h"

using namespace bondsim;
using dae::ExprId;
using dae::Op;
using test::Recorder;
using test::SystemBuilder;

namespace {

struct RunResult {
  Recorder rec;
  solve::RunStats stats;
  std::vector<std::string> warnings;
};

RunResult simulate(dae::System sys, double t_end, double dt, double rtol, double atol) {
  const dae::CompiledDae model(dae::analyse(std::move(sys)));
  solve::SolverOptions opt;
  opt.t_end = t_end;
  opt.output_interval = dt;
  opt.rtol = rtol;
  opt.atol = atol;
  solve::Simulator sim(model, opt);
  RunResult r;
  sim.add_observer(r.rec);
  const solve::RunOutcome o = sim.run();
  EXPECT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  r.stats = sim.stats();
  r.warnings = sim.warnings();
  return r;
}

}  // namespace

TEST(IndexReduction, InertiaDrivenByAFlowSource) {
  // Sf: f = A cos(w t) into a 1-junction with I (m) and R (r).  The source's effort is
  // e = m f' + r f = -m A w sin(w t) + r A cos(w t).  The model fixes p(0) = 0, which the
  // source contradicts (p(0) = m A): initialisation must move it and say so.
  const double A = 0.7, w = 3.0, m = 2.0, r = 0.5;
  SystemBuilder b;
  const ExprId p = b.unknown("I.p", 0.0, true), f = b.unknown("Sf.f"), e = b.unknown("Sf.e");
  const ExprId eR = b.unknown("R.e");
  b.eq(f, b.mul(b.c(A), b.fn(Op::Cos, b.mul(b.c(w), b.t()))), "Sf");
  b.eq(e, b.add(b.der(p), eR), "1-junction");
  b.eq(f, b.div(p, b.c(m)), "I");
  b.eq(eR, b.mul(b.c(r), f), "R");
  b.output("e_N", e);
  b.output("p_Ns", p);
  const RunResult run = simulate(b.take(), 4.0, 0.01, 1e-9, 1e-11);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("initial value I.p = 0 changed to 1.4"), std::string::npos)
      << run.warnings[0];
  double worst_e = 0, worst_p = 0;
  for (std::size_t i = 0; i < run.rec.t.size(); ++i) {
    const double t = run.rec.t[i];
    worst_e = std::max(worst_e, std::fabs(run.rec.at(i, "e_N") -
                                          (-m * A * w * std::sin(w * t) + r * A * std::cos(w * t))));
    worst_p = std::max(worst_p, std::fabs(run.rec.at(i, "p_Ns") - m * A * std::cos(w * t)));
  }
  // f = A cos(w t) is substituted, so p is integrated from the differentiated
  // constraint A cos(w t) = p / m: its error is IDA's global error, measured 2.6e-8 at
  // rtol 1e-9 over two periods.  e = der(p) + r f reads der(p) from IDA's interpolating
  // polynomial at the output times (measured 3.2e-7 on an amplitude of 4.2).  The
  // bounds keep a factor ~3-10 over the measured values; a wrong reduction or a wrong
  // initial momentum would give errors of order 1.
  EXPECT_LT(worst_p, 3e-7);
  EXPECT_LT(worst_e, 1e-6);
  EXPECT_EQ(run.stats.constraints, 1u);
  // The dropped constraint drifts by the same global error.
  EXPECT_LT(run.stats.constraint_drift, 2e-7);
}

TEST(IndexReduction, VelocityLevelConstraintOfALever) {
  // Two masses joined by a lever at velocity level, v1 = r v2 (index 2), pushed by
  // F = sin t on mass 1; the lever force lam acts as -lam on 1 and +r lam on 2.
  // Eliminating lam: v2' = F / (m1 r + m2 / r), so v2 = (1 - cos t) / (m1 r + m2 / r).
  const double m1 = 1.5, m2 = 0.5, ratio = 2.0;
  SystemBuilder b;
  const ExprId x1 = b.unknown("x1", 0.0, true), x2 = b.unknown("x2", 0.0, true);
  const ExprId v1 = b.unknown("v1", 0.0, true), v2 = b.unknown("v2", 0.0, true);
  const ExprId lam = b.unknown("lam");
  b.eq(b.der(x1), v1);
  b.eq(b.der(x2), v2);
  b.eq(b.mul(b.c(m1), b.der(v1)), b.sub(b.fn(Op::Sin, b.t()), lam));
  b.eq(b.mul(b.c(m2), b.der(v2)), b.mul(b.c(ratio), lam));
  b.eq(v1, b.mul(b.c(ratio), v2), "lever");
  b.output("v2_mps", v2);
  b.output("x2_m", x2);
  b.output("lam_N", lam);
  const RunResult run = simulate(b.take(), 5.0, 0.01, 1e-10, 1e-12);
  const double M = m1 * ratio + m2 / ratio;
  double worst_v = 0, worst_x = 0, worst_l = 0;
  for (std::size_t i = 0; i < run.rec.t.size(); ++i) {
    const double t = run.rec.t[i];
    worst_v = std::max(worst_v, std::fabs(run.rec.at(i, "v2_mps") - (1 - std::cos(t)) / M));
    worst_x = std::max(worst_x, std::fabs(run.rec.at(i, "x2_m") - (t - std::sin(t)) / M));
    worst_l = std::max(worst_l, std::fabs(run.rec.at(i, "lam_N") - m2 * std::sin(t) / M / ratio));
  }
  // Global error of a smooth 5 s run at rtol 1e-10: measured 9.7e-10 (v2), 1.9e-9 (x2),
  // 2.0e-9 (lam).  Bounds: ~5x that; a wrong index reduction would be O(1).
  EXPECT_LT(worst_v, 5e-9);
  EXPECT_LT(worst_x, 1e-8);
  EXPECT_LT(worst_l, 1e-8);
  EXPECT_EQ(run.stats.constraints, 1u);
  // The dropped constraint v1 = r v2 is linear in the integrated velocities, which the
  // differentiated form keeps to rounding: measured 3.2e-27.  Bound: a hundred times
  // the rounding of O(1) velocities.
  EXPECT_LT(run.stats.constraint_drift, 1e-14);
}

TEST(IndexReduction, CartesianPendulumAgainstTheAngleEquation) {
  // x = L sin th, y = -L cos th; the independent reference integrates
  // th'' = -(g/L) sin th with classical RK4 at h = 1e-4 (error ~1e-13 over 3 s).
  const double L = 1.0, g = 9.81, th0 = 1.0;
  SystemBuilder b;
  const ExprId x = b.unknown("x", L * std::sin(th0), true), y = b.unknown("y", -0.5);
  const ExprId u = b.unknown("u", 0.0, true), v = b.unknown("v", 0.0, true);
  const ExprId lam = b.unknown("lambda");
  b.eq(b.der(x), u);
  b.eq(b.der(y), v);
  b.eq(b.der(u), b.neg(b.mul(lam, x)));
  b.eq(b.der(v), b.sub(b.neg(b.mul(lam, y)), b.c(g)));
  b.eq(b.add(b.mul(x, x), b.mul(y, y)), b.c(L * L), "rod");
  b.output("x_m", x);
  b.output("y_m", y);
  const RunResult run = simulate(b.take(), 3.0, 0.01, 1e-10, 1e-12);
  EXPECT_TRUE(run.warnings.empty());  // y's start was only a guess

  double th = th0, om = 0.0, t = 0.0;
  const double h = 1e-4;
  auto f = [&](double a) { return -(g / L) * std::sin(a); };
  double worst = 0.0;
  for (std::size_t i = 0; i < run.rec.t.size(); ++i) {
    while (t < run.rec.t[i] - 1e-12) {
      const double k1t = om, k1o = f(th);
      const double k2t = om + 0.5 * h * k1o, k2o = f(th + 0.5 * h * k1t);
      const double k3t = om + 0.5 * h * k2o, k3o = f(th + 0.5 * h * k2t);
      const double k4t = om + h * k3o, k4o = f(th + h * k3t);
      th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      om += h / 6 * (k1o + 2 * k2o + 2 * k3o + k4o);
      t += h;
    }
    worst = std::max(worst, std::fabs(run.rec.at(i, "x_m") - L * std::sin(th)));
    worst = std::max(worst, std::fabs(run.rec.at(i, "y_m") + L * std::cos(th)));
  }
  // Index 3 reduced to 1: the position constraint is only enforced at t0, so its drift
  // adds to the global error; measured 1.8e-8 for both at rtol 1e-10 over 3 s (about
  // 1.5 periods).  Bounds: a factor ~10 above that.
  EXPECT_LT(worst, 2e-7);
  EXPECT_EQ(run.stats.constraints, 4u);
  EXPECT_LT(run.stats.constraint_drift, 2e-7);
}
