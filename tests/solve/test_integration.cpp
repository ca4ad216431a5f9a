// IDA integration of index-1 systems (solve/simulator.h) against analytic solutions:
// output grid, tolerances, dense and KLU linear solvers giving the same answer.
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

// Damped oscillator m x'' + c x' + k x = 0 written as a DAE with an algebraic force:
// der(x) = v, m der(v) = F, F = -k x - c v.  x(0) = 1, v(0) = 0.
dae::System damped_oscillator(double m, double c, double k) {
  SystemBuilder b;
  const ExprId x = b.unknown("x", 1.0, true), v = b.unknown("v", 0.0, true);
  const ExprId F = b.unknown("F");
  b.eq(b.der(x), v);
  b.eq(b.mul(b.c(m), b.der(v)), F);
  b.eq(F, b.sub(b.mul(b.c(-k), x), b.mul(b.c(c), v)));
  b.output("x_m", x);
  b.output("F_N", F);
  b.output("v_mps", v);
  return b.take();
}

// The exact solution of the underdamped oscillator above.
double exact_x(double m, double c, double k, double t) {
  const double zeta_w = c / (2 * m), wd = std::sqrt(k / m - zeta_w * zeta_w);
  return std::exp(-zeta_w * t) * (std::cos(wd * t) + zeta_w / wd * std::sin(wd * t));
}

Recorder run(const dae::CompiledDae& m, solve::SolverOptions opt, solve::RunOutcome* outcome = nullptr,
             solve::RunStats* stats = nullptr) {
  solve::Simulator sim(m, opt);
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  if (outcome) *outcome = o;
  if (stats) *stats = sim.stats();
  EXPECT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  return rec;
}

}  // namespace

TEST(Integration, DampedOscillatorMatchesTheExactSolution) {
  const double m = 2.0, c = 0.4, k = 50.0;
  const dae::CompiledDae model(dae::analyse(damped_oscillator(m, c, k)));
  solve::SolverOptions opt;
  opt.t_end = 5.0;
  opt.output_interval = 0.01;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  const Recorder rec = run(model, opt);
  ASSERT_EQ(rec.t.size(), 501u);
  EXPECT_EQ(rec.t.front(), 0.0);
  EXPECT_EQ(rec.t.back(), 5.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    EXPECT_NEAR(rec.t[i], 0.01 * static_cast<double>(i), 1e-12);
    worst = std::max(worst, std::fabs(rec.at(i, "x_m") - exact_x(m, c, k, rec.t[i])));
    // The algebraic force satisfies its equation at every output (interpolated values
    // of an index-1 system: to the Newton tolerance, far below 1e-9 of k |x|).
    EXPECT_NEAR(rec.at(i, "F_N"), -k * rec.at(i, "x_m") - c * rec.at(i, "v_mps"), 1e-9 * k);
  }
  // BDF's global error over ~8 periods at rtol 1e-9: measured 3.2e-9 (IDA controls the
  // local error; it accumulates roughly linearly with the number of periods).  Bound:
  // ~3x that.
  EXPECT_LT(worst, 1e-8);
}

TEST(Integration, DenseAndSparseLinearSolversAgree) {
  const dae::CompiledDae model(dae::analyse(damped_oscillator(1.0, 0.1, 10.0)));
  solve::SolverOptions opt;
  opt.t_end = 3.0;
  opt.output_interval = 0.05;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  solve::RunStats dense_stats, sparse_stats;
  opt.linear_solver = solve::LinearSolverKind::Dense;
  const Recorder dense = run(model, opt, nullptr, &dense_stats);
  opt.linear_solver = solve::LinearSolverKind::Sparse;
  const Recorder sparse = run(model, opt, nullptr, &sparse_stats);
  EXPECT_EQ(dense_stats.linear_solver, "dense");
  EXPECT_EQ(sparse_stats.linear_solver, "klu");
  ASSERT_EQ(dense.t.size(), sparse.t.size());
  // Both factor the same analytic matrix; the step sequences agree, and the results
  // differ only by the rounding of two LU factorisations.
  EXPECT_EQ(dense_stats.steps, sparse_stats.steps);
  for (std::size_t i = 0; i < dense.t.size(); ++i)
    EXPECT_NEAR(dense.rows[i][0], sparse.rows[i][0], 1e-12);
}

TEST(Integration, OutputGridEndsExactlyAtTEnd) {
  const dae::CompiledDae model(dae::analyse(damped_oscillator(1.0, 0.1, 10.0)));
  solve::SolverOptions opt;
  opt.t_end = 1.05;
  opt.output_interval = 0.1;  // 1.05 is not on the grid: the last row is t_end itself
  const Recorder rec = run(model, opt);
  ASSERT_EQ(rec.t.size(), 12u);
  EXPECT_NEAR(rec.t[10], 1.0, 1e-15);
  EXPECT_EQ(rec.t[11], 1.05);
}

TEST(Integration, StatisticsCountTheWork) {
  const dae::CompiledDae model(dae::analyse(damped_oscillator(1.0, 0.1, 10.0)));
  solve::SolverOptions opt;
  opt.t_end = 2.0;
  opt.output_interval = 0.1;
  solve::RunStats s;
  run(model, opt, nullptr, &s);
  EXPECT_GT(s.steps, 20);
  EXPECT_GE(s.residual_evals, s.steps);
  EXPECT_GT(s.jacobian_evals, 0);
  EXPECT_LE(s.jacobian_evals, s.residual_evals);
  EXPECT_EQ(s.outputs, 21);
  EXPECT_EQ(s.restarts, 1);
  EXPECT_EQ(s.unknowns, 2u);  // with m = 1, F = der(v) is an alias and goes
}

TEST(Integration, SolverFailureIsReportedWithTheTime) {
  // x' = 1, y^2 = 1 - x: no real y once x passes 1, at t = 1.
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true), y = b.unknown("y", 1.0);
  b.eq(b.der(x), b.c(1.0));
  b.eq(b.mul(y, y), b.sub(b.c(1.0), x));
  b.output("x", x);
  const dae::CompiledDae model(dae::analyse(b.take()));
  solve::SolverOptions opt;
  opt.t_end = 2.0;
  opt.output_interval = 0.1;
  solve::Simulator sim(model, opt);
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  EXPECT_EQ(o.end, solve::RunEnd::Failed);
  EXPECT_NE(o.message.find("IDA failed at t = "), std::string::npos) << o.message;
  EXPECT_LT(o.t_reached, 1.0 + 1e-3);
  EXPECT_GE(rec.t.size(), 10u);  // the rows before the failure were delivered
  EXPECT_EQ(rec.how, solve::RunEnd::Failed);
}

namespace {
// Reads only the outputs: the solver then interpolates just what they need.
class OutputsOnly : public Recorder {
 public:
  bool needs_state() const override { return false; }
};
}  // namespace

TEST(Integration, OutputsAreTheSameWhetherOrNotTheStateIsInterpolated) {
  const dae::CompiledDae model(dae::analyse(damped_oscillator(2.0, 0.4, 50.0)));
  solve::SolverOptions opt;
  opt.t_end = 2.0;
  opt.output_interval = 0.003;  // several rows per step
  Recorder full;
  OutputsOnly partial;
  {
    solve::Simulator sim(model, opt);
    sim.add_observer(full);
    ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  }
  {
    solve::Simulator sim(model, opt);
    sim.add_observer(partial);
    ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  }
  ASSERT_EQ(full.rows.size(), partial.rows.size());
  for (std::size_t i = 0; i < full.rows.size(); ++i)
    EXPECT_EQ(full.rows[i], partial.rows[i]) << "row " << i;  // same arithmetic, bit for bit
}

namespace {
// Checks, at every sample, that the state it is given agrees with the outputs.
class StateReader : public solve::Observer {
 public:
  StateReader(std::size_t x_slot, std::size_t v_slot) : x_(x_slot), v_(v_slot) {}
  void sample(const solve::Sample& s) override {
    worst = std::max(worst, std::fabs(s.y[x_] - s.outputs[0]));
    worst = std::max(worst, std::fabs(s.yp[x_] - s.y[v_]));  // der(x) = v, to interpolation error
    ++samples;
  }
  double worst = 0.0;
  int samples = 0;

 private:
  std::size_t x_, v_;
};
}  // namespace

TEST(Integration, ObserversThatNeedTheStateGetAllOfIt) {
  const dae::CompiledDae model(dae::analyse(damped_oscillator(2.0, 0.4, 50.0)));
  std::size_t xs = 0, vs = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    if (model.dae().unknowns[i].name == "x") xs = i;
    if (model.dae().unknowns[i].name == "v") vs = i;
  }
  solve::SolverOptions opt;
  opt.t_end = 2.0;
  opt.output_interval = 0.003;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  solve::Simulator sim(model, opt);
  StateReader reader(xs, vs);
  sim.add_observer(reader);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  EXPECT_EQ(reader.samples, 668);
  // The interpolant's derivative matches v to its own accuracy, orders above rtol 1e-9:
  // measured 4.8e-8.  Bound: ~4x that.
  EXPECT_LT(reader.worst, 2e-7);
}
