// The step hook for the IPC runtime (solve/observer.h InputExchange): exchange times,
// the values sent, inputs changed between steps with a clean restart; and a stop
// request ending the run between output rows.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/compiled.h"
#include "bondsim/solve/simulator.h"
#include "tests/dae/system_builder.h"
#include "tests/solve/recorder.h"

using namespace bondsim;
using dae::ExprId;
using test::Recorder;
using test::SystemBuilder;

namespace {

// The builder's system exchanging every 0.25 s: it sends unknown 0 as x_m and receives
// input 0.
dae::System exchanging_x(SystemBuilder& b) {
  dae::System sys = b.take();
  dae::IpcSpec ipc;
  ipc.sends.push_back({"x_m", sys.pool.var(0)});
  ipc.receives = {0};
  ipc.interval = 0.25;
  sys.ipc = ipc;
  return sys;
}

// Sets the input to the exchange count (0, 1, 2, ...) and records what it was sent.
class Staircase : public solve::InputExchange {
 public:
  double interval() const override { return 0.25; }
  bool exchange(double t, std::span<const double> sends, std::span<double> inputs) override {
    times.push_back(t);
    sent.push_back(sends[0]);
    inputs[0] = static_cast<double>(times.size() - 1);
    return true;
  }
  std::vector<double> times, sent;
};

dae::System integrator_of_input() {
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true);
  const ExprId u = b.input("u_mps", 0.0);
  b.eq(b.der(x), u);
  b.output("x_m", x);
  b.output("u_mps", u);
  return exchanging_x(b);
}

}  // namespace

TEST(Exchange, InputsAreSetAtExchangeTimesAndHeldBetween) {
  const dae::CompiledDae model(dae::analyse(integrator_of_input()));
  solve::SolverOptions opt;
  opt.t_end = 1.0;
  opt.output_interval = 0.1;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  solve::Simulator sim(model, opt);
  Staircase stairs;
  Recorder rec;
  sim.add_observer(rec);
  sim.set_exchange(&stairs);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  // Exchanges at 0, 0.25, 0.5, 0.75, 1.0.
  ASSERT_EQ(stairs.times.size(), 5u);
  for (std::size_t i = 0; i < stairs.times.size(); ++i)
    EXPECT_NEAR(stairs.times[i], 0.25 * static_cast<double>(i), 1e-15);
  // u = i on [0.25 i, 0.25 (i+1)): x is piecewise linear, x(0.25 i) = 0.25 * i(i-1)/2.
  auto exact = [](double t) {
    const double i = std::floor(t / 0.25 + 1e-9);
    return 0.25 * i * (i - 1) / 2 + i * (t - 0.25 * i);
  };
  for (std::size_t i = 0; i < stairs.times.size(); ++i)
    EXPECT_NEAR(stairs.sent[i], exact(stairs.times[i]), 1e-10) << "t=" << stairs.times[i];
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    EXPECT_NEAR(rec.at(i, "x_m"), exact(rec.t[i]), 1e-10) << "t=" << rec.t[i];
    // A row at an exchange shows the input that exchange set, with the state it restarts from.
    EXPECT_EQ(rec.at(i, "u_mps"), std::floor(rec.t[i] / 0.25 + 1e-9)) << "t=" << rec.t[i];
  }
  // The start, then once per exchange that changed the input, the one at t_end included
  // (its row is taken after the restart).
  EXPECT_EQ(sim.stats().restarts, 6);
}

namespace {
// Requests a stop once the run passes t_stop, the way the CLI's signal handler does.
class Stopper : public solve::Observer {
 public:
  Stopper(std::atomic<int>& flag, double t_stop) : flag_(flag), t_stop_(t_stop) {}
  void sample(const solve::Sample& s) override {
    if (s.t >= t_stop_) flag_.store(2);
  }

 private:
  std::atomic<int>& flag_;
  double t_stop_;
};
}  // namespace

TEST(Exchange, StopRequestEndsTheRunAfterTheLastCompleteRow) {
  const dae::CompiledDae model(dae::analyse(integrator_of_input()));
  std::atomic<int> stop{0};
  solve::SolverOptions opt;
  opt.t_end = 10.0;
  opt.output_interval = 0.1;
  opt.stop_request = &stop;
  solve::Simulator sim(model, opt);
  Stopper stopper(stop, 0.5);
  Recorder rec;
  sim.add_observer(rec);
  sim.add_observer(stopper);
  const solve::RunOutcome o = sim.run();
  EXPECT_EQ(o.end, solve::RunEnd::Interrupted);
  EXPECT_EQ(rec.how, solve::RunEnd::Interrupted);
  ASSERT_EQ(rec.t.size(), 6u);  // 0 .. 0.5
  EXPECT_NEAR(rec.t.back(), 0.5, 1e-12);
}

namespace {

// Sets the input to the next of its values at each exchange.
class Sequence : public solve::InputExchange {
 public:
  explicit Sequence(std::vector<double> values) : values_(std::move(values)) {}
  double interval() const override { return 0.25; }
  bool exchange(double, std::span<const double>, std::span<double> inputs) override {
    inputs[0] = values_[std::min(count_++, values_.size() - 1)];
    return true;
  }

 private:
  std::vector<double> values_;
  std::size_t count_ = 0;
};

}  // namespace

TEST(Exchange, RowsAtAnExchangeThatMovesARelationAcrossShowTheRestartedPoint) {
  // x' = f, f = u - x where u - x > 0, else 0: x follows u from below, u - x decaying as
  // e^-t.  The exchange at 0.5 s moves u from above x to far below it: the relation's
  // held mode (true) no longer holds.  The restart there initialises with the held mode,
  // and the event iteration switches it and initialises again.
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true);
  const ExprId f = b.unknown("f");
  const ExprId u = b.input("u_m", 10.0);
  b.eq(b.der(x), f);
  b.eq(f, b.select(b.bin(dae::Op::Gt, b.sub(u, x), b.c(0.0)), b.sub(u, x), b.c(0.0)));
  b.output("f_m", f);
  const dae::CompiledDae model(dae::analyse(exchanging_x(b)));
  solve::SolverOptions opt;
  opt.t_end = 1.0;
  opt.output_interval = 0.125;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  solve::Simulator sim(model, opt);
  Sequence exchange({10.0, 10.5, -10.0, -10.5, -11.0});
  sim.set_exchange(&exchange);
  Recorder rec;
  sim.add_observer(rec);
  const solve::RunOutcome o = sim.run();
  ASSERT_EQ(o.end, solve::RunEnd::Completed) << o.message;
  ASSERT_EQ(rec.t.size(), 9u);
  // The start, then one restart after each exchange that changed u (t0, 0.25, 0.5, 0.75
  // and 1 s), and the event iteration's second one at 0.5 s.
  ASSERT_EQ(model.relations().size(), 1u);
  EXPECT_EQ(sim.stats().restarts, 7);
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double t = rec.t[i];
    const double gap_at_025 = 10.5 - 10.0 * (1 - std::exp(-0.25));
    // A row at an exchange time shows the point the integration restarts from: the
    // state, the exchange's input and the mode it sets (f jumps there).
    const double expected = t < 0.25 ? 10.0 * std::exp(-t) : (t < 0.5 ? gap_at_025 * std::exp(-(t - 0.25)) : 0.0);
    // rtol 1e-10 on values ~10, through the restarts: measured at most 2.7e-9.
    EXPECT_NEAR(rec.at(i, "f_m"), expected, 1e-8) << "t = " << t;
  }
}
