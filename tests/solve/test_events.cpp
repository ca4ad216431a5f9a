// Events (solve/simulator.h): relations under if() become root functions, modes are held
// between crossings and the solver restarts consistently; event times against the
// analytic ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

solve::SolverOptions options(double t_end, double dt, double rtol = 1e-10, double atol = 1e-12) {
  solve::SolverOptions o;
  o.t_end = t_end;
  o.output_interval = dt;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

}  // namespace

TEST(Events, BouncingMassOnACompliantGround) {
  // Height x, dropped from h at rest; the ground pushes with k (-x) while x < 0.
  // Free fall reaches x = 0 at t1 = sqrt(2h/g) with speed v0 = g t1.  In contact,
  // x = (mg/k)(cos w s - 1) - (v0/w) sin w s (s = t - t1, w = sqrt(k/m)), which is 0 again
  // after s = (2 pi - 2 phi) / w with phi = atan2(v0 / w, mg / k); the mass leaves with
  // speed v0 (no damping) and lands again 2 v0 / g later.
  const double m = 1.0, g = 9.81, k = 1e4, h = 1.0;
  SystemBuilder b;
  const ExprId x = b.unknown("x", h, true), v = b.unknown("v", 0.0, true);
  const ExprId Fc = b.unknown("Fc");
  b.eq(b.der(x), v);
  b.eq(b.mul(b.c(m), b.der(v)), b.add(b.c(-m * g), Fc));
  b.eq(Fc, b.select(b.bin(Op::Lt, x, b.c(0.0)), b.mul(b.c(-k), x), b.c(0.0)), "ground");
  b.output("x_m", x);
  const dae::CompiledDae model(dae::analyse(b.take()));
  ASSERT_EQ(model.relations().size(), 1u);
  solve::Simulator sim(model, options(1.5, 0.01));
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  ASSERT_EQ(o.end, solve::RunEnd::Completed) << o.message;

  const double t1 = std::sqrt(2 * h / g), v0 = g * t1, w = std::sqrt(k / m);
  const double phi = std::atan2(v0 / w, m * g / k);
  const double t2 = t1 + (2 * std::numbers::pi - 2 * phi) / w;
  const double t3 = t2 + 2 * v0 / g;
  ASSERT_GE(rec.events.size(), 3u);
  // The crossing times carry the integration error of x (rtol 1e-10 on O(1) values,
  // so ~1e-10 m at ~4 m/s, i.e. ~1e-10 s) plus IDA's root tolerance (~1e-14 s);
  // 1e-8 s leaves two orders of margin.
  EXPECT_NEAR(rec.events[0].first, t1, 1e-8);
  EXPECT_NEAR(rec.events[1].first, t2, 1e-8);
  EXPECT_NEAR(rec.events[2].first, t3, 1e-8);
  EXPECT_NE(rec.events[0].second.find("became true"), std::string::npos) << rec.events[0].second;
  EXPECT_NE(rec.events[1].second.find("became false"), std::string::npos);
  EXPECT_NE(rec.events[0].second.find("test.bgm:12:5"), std::string::npos) << rec.events[0].second;
  EXPECT_EQ(sim.stats().events, static_cast<long>(rec.events.size()));
  // Between the contacts the flight is exact free fall from the rebound, up to the
  // integration error carried through the contact: measured 8.0e-9 m.  Bound: ~4x.
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double t = rec.t[i];
    if (t > t2 + 0.01 && t < t3 - 0.01) {
      const double s = t - t2;
      EXPECT_NEAR(rec.at(i, "x_m"), v0 * s - 0.5 * g * s * s, 3e-8) << "t=" << t;
    }
  }
}

TEST(Events, TimeEventSwitchesTheRightHandSideExactly) {
  // x' = if(t < 0.5, 1, -1): x rises to 0.5, then falls back to 0 at t = 1.
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true);
  b.eq(b.der(x), b.select(b.bin(Op::Lt, b.t(), b.c(0.5)), b.c(1.0), b.c(-1.0)));
  b.output("x", x);
  const dae::CompiledDae model(dae::analyse(b.take()));
  solve::Simulator sim(model, options(1.0, 0.1, 1e-8, 1e-10));
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  ASSERT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  ASSERT_EQ(rec.events.size(), 1u);
  // Root finding on g = 0.5 - t, exact linear: located to IDA's root tolerance.
  EXPECT_NEAR(rec.events[0].first, 0.5, 1e-12);
  // Piecewise linear x is integrated exactly by BDF in each mode.
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double t = rec.t[i];
    EXPECT_NEAR(rec.rows[i][0], t < 0.5 ? t : 1.0 - t, 1e-10) << "t=" << t;
  }
}

TEST(Events, InitialModeFollowsTheConsistentState) {
  // Start inside the ground (x = -0.01): the contact force must be on from t = 0, and the
  // mass is pushed out (x rises first).  The relation's operand x is a state, but the
  // mode is decided from the consistent initial values, not from guesses.
  const double k = 1e3;
  SystemBuilder b;
  const ExprId x = b.unknown("x", -0.01, true), v = b.unknown("v", 0.0, true);
  const ExprId Fc = b.unknown("Fc", 0.0);
  b.eq(b.der(x), v);
  b.eq(b.der(v), b.add(b.c(-9.81), Fc));
  b.eq(Fc, b.select(b.bin(Op::Lt, x, b.c(0.0)), b.mul(b.c(-k), x), b.c(0.0)));
  b.output("x", x);
  b.output("Fc", Fc);
  const dae::CompiledDae model(dae::analyse(b.take()));
  solve::Simulator sim(model, options(0.02, 0.001));
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  ASSERT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  EXPECT_DOUBLE_EQ(rec.at(0, "Fc"), 10.0);
  EXPECT_GT(rec.at(5, "x"), -0.01);
}

TEST(Events, ABranchUndefinedPastItsBoundaryDoesNotStopTheStep) {
  // A mass at speed v0 against a Hunt-Crossley wall without damping: depth d = -x,
  // F = k max(d, 0)^1.5.  max() is an event (d >= 0); in its mode d >= 0 the branch
  // d^1.5 is NaN once d < 0, i.e. in every step across the separation.  The mass must
  // still leave: energy m v^2 / 2 + k d^2.5 / 2.5 is conserved, so it leaves at -v0 after
  // T = 2 (dm / v0) I, dm = (5 m v0^2 / (4 k))^0.4 the deepest point and
  // I = int_0^1 (1 - u^2.5)^(-1/2) du = B(1/p, 1/2) / p with p = 2.5.
  const double m = 1.0, k = 1e8, v0 = 1.0, x0 = 0.01;
  SystemBuilder b;
  const ExprId x = b.unknown("x", x0, true), v = b.unknown("v", -v0, true);
  const ExprId F = b.unknown("F");
  const ExprId d = b.neg(x);
  b.eq(b.der(x), v);
  b.eq(b.mul(b.c(m), b.der(v)), F);
  b.eq(F, b.mul(b.c(k), b.bin(Op::Pow, b.select(b.bin(Op::Ge, d, b.c(0.0)), d, b.c(0.0)), b.c(1.5))), "wall");
  b.output("v_mps", v);
  const dae::CompiledDae model(dae::analyse(b.take()));
  ASSERT_EQ(model.relations().size(), 1u);
  solve::Simulator sim(model, options(0.05, 0.001));
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  ASSERT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  ASSERT_EQ(rec.events.size(), 2u);
  const double p = 2.5, dm = std::pow(5 * m * v0 * v0 / (4 * k), 0.4);
  const double I = std::tgamma(1 / p) * std::sqrt(std::numbers::pi) / (p * std::tgamma(1 / p + 0.5));
  const double t_on = x0 / v0, T = 2 * dm / v0 * I;
  // Event times within the integration error (rtol 1e-10 on ~1e-2 m at 1 m/s: ~1e-12 s)
  // and IDA's root tolerance: measured 2.7e-16 s and 4.6e-13 s (T = 2.03 ms); 1e-9 s
  // leaves margin.  Without the branches that hold past the boundary the run stagnated
  // at the separation.
  EXPECT_NEAR(rec.events[0].first, t_on, 1e-9);
  EXPECT_NEAR(rec.events[1].first - rec.events[0].first, T, 1e-9);
  // It leaves with the speed it came with (no damping): measured 2.1e-9 of v0.
  EXPECT_NEAR(rec.at(rec.t.size() - 1, "v_mps"), v0, 1e-8);
}
