// Held values (dae::System::holds, `hold NAME = EXPR;`): taken from the state at the
// start and right after every answered exchange, constant in between; not taken after
// an unanswered exchange; and the exchange at events (InputExchange::exchange_at_events)
// at the instant of a root, with the state there.
#include <gtest/gtest.h>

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

// Exchanges every 0.25 s, changes no input, and answers only while `answering`.
class Silent : public solve::InputExchange {
 public:
  explicit Silent(double until = 1e300, bool at_events = false) : until_(until), at_events_(at_events) {}
  double interval() const override { return 0.25; }
  bool exchange(double t, std::span<const double> sends, std::span<double>) override {
    times.push_back(t);
    sent.push_back(sends.empty() ? 0.0 : sends[0]);
    answered_ = t < until_;
    return false;
  }
  bool answered() const override { return answered_; }
  bool exchange_at_events() const override { return at_events_; }
  std::vector<double> times, sent;

 private:
  double until_;
  bool at_events_;
  bool answered_ = true;
};

// x' = 1 (x = t), h held from x, y' = h: y is the integral of the staircase h(t) =
// x at the last exchange.
dae::System integral_of_held_time() {
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true);
  const ExprId y = b.unknown("y", 0.0, true);
  const ExprId h = b.input("h", -7.0);  // never seen: taken at the start
  b.eq(b.der(x), b.c(1.0));
  b.eq(b.der(y), h);
  b.output("y", y);
  b.output("h", h);
  dae::System sys = b.take();
  sys.holds.push_back({0, x, {}});
  dae::IpcSpec ipc;
  ipc.sends.push_back({"x", x});
  ipc.interval = 0.25;
  sys.ipc = ipc;
  return sys;
}

solve::SolverOptions tight(double t_end) {
  solve::SolverOptions opt;
  opt.t_end = t_end;
  opt.output_interval = 0.1;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  return opt;
}

// The integral of h(t) = 0.25 floor(t / 0.25) (the staircase held at 0, 0.25, ...),
// with the stairs frozen from t_freeze on.
double staircase_integral(double t, double t_freeze = 1e300) {
  double y = 0.0, s = 0.0;
  for (double a = 0.0; a < t; a += 0.25) {
    if (a < t_freeze + 1e-12) s = a;
    y += s * (std::min(a + 0.25, t) - a);
  }
  return y;
}

}  // namespace

TEST(Holds, TakenAtTheStartAndAfterEveryExchange) {
  const dae::CompiledDae model(dae::analyse(integral_of_held_time()));
  solve::Simulator sim(model, tight(1.0));
  Silent x;
  Recorder rec;
  sim.add_observer(rec);
  sim.set_exchange(&x);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  ASSERT_EQ(x.times.size(), 5u);
  // h changes at every exchange although no input was received: the solver stops and
  // restarts there.  IDA integrates the piecewise-constant y' exactly (to 1e-12).
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    EXPECT_NEAR(rec.at(i, "h"), 0.25 * std::floor(rec.t[i] / 0.25 + 1e-9), 1e-10) << "t=" << rec.t[i];
    EXPECT_NEAR(rec.at(i, "y"), staircase_integral(rec.t[i]), 1e-10) << "t=" << rec.t[i];
  }
}

TEST(Holds, KeptThroughAnUnansweredExchange) {
  const dae::CompiledDae model(dae::analyse(integral_of_held_time()));
  solve::Simulator sim(model, tight(1.0));
  Silent x(0.3);  // answers at 0 and 0.25 only
  Recorder rec;
  sim.add_observer(rec);
  sim.set_exchange(&x);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    EXPECT_NEAR(rec.at(i, "h"), rec.t[i] < 0.25 - 1e-9 ? 0.0 : 0.25, 1e-10) << "t=" << rec.t[i];
    EXPECT_NEAR(rec.at(i, "y"), staircase_integral(rec.t[i], 0.25), 1e-10) << "t=" << rec.t[i];
  }
}

TEST(Holds, TakenOnceWithoutAnExchange) {
  dae::System sys = integral_of_held_time();
  sys.ipc.reset();
  const dae::CompiledDae model(dae::analyse(sys));
  solve::Simulator sim(model, tight(1.0));
  Recorder rec;
  sim.add_observer(rec);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    EXPECT_EQ(rec.at(i, "h"), 0.0) << "t=" << rec.t[i];  // x(0), not the initial -7
    EXPECT_NEAR(rec.at(i, "y"), 0.0, 1e-12) << "t=" << rec.t[i];
  }
}

namespace {
// x' = 1; z' = if(x > 0.3, 1, 0): one event at t = 0.3.  h is held from x.
dae::System held_across_an_event() {
  dae::System sys = integral_of_held_time();
  dae::ExprPool& p = sys.pool;
  dae::Variable z;
  z.name = "z";
  z.start_fixed = true;
  sys.vars.push_back(z);
  const ExprId zl = p.var(2), x = p.var(0);
  dae::Equation e;
  e.residual = p.sub(p.der(2), p.select(p.binary(dae::Op::Gt, x, p.constant(0.3)), p.constant(1.0), p.constant(0.0)));
  e.origin = "z";
  sys.eqs.push_back(e);
  sys.outputs.push_back({"z", zl, {}});
  return sys;
}
}  // namespace

TEST(Holds, ExchangeAtEventsAddsOneAtTheRootAndTakesTheHoldsThere) {
  const dae::CompiledDae model(dae::analyse(held_across_an_event()));
  solve::Simulator sim(model, tight(1.0));
  Silent x(1e300, true);
  Recorder rec;
  sim.add_observer(rec);
  sim.set_exchange(&x);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  // 0, 0.25, the event at 0.3 (IDA's root to its tolerance), 0.5, 0.75, 1.
  ASSERT_EQ(x.times.size(), 6u);
  EXPECT_NEAR(x.times[2], 0.3, 1e-9);
  EXPECT_NEAR(x.sent[2], 0.3, 1e-9);  // the state at the event
  EXPECT_EQ(sim.stats().event_exchanges, 1);
  // h = 0.3 on [0.3, 0.5): y has the extra stair.
  const double t_event = x.times[2];
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double t = rec.t[i];
    const double h = t < 0.25 - 1e-9 ? 0.0 : (t < t_event ? 0.25 : 0.25 * std::floor(t / 0.25 + 1e-9));
    const double held = (t >= t_event && t < 0.5 - 1e-9) ? t_event : h;
    EXPECT_NEAR(rec.at(i, "h"), held, 1e-9) << "t=" << t;
    double y = staircase_integral(t);
    if (t > t_event) y += (t_event - 0.25) * (std::min(t, 0.5) - t_event);
    EXPECT_NEAR(rec.at(i, "y"), y, 1e-9) << "t=" << t;
    EXPECT_NEAR(rec.at(i, "z"), std::max(0.0, t - 0.3), 1e-9) << "t=" << t;
  }
}

TEST(Holds, NoExchangeAtEventsUnlessAsked) {
  const dae::CompiledDae model(dae::analyse(held_across_an_event()));
  solve::Simulator sim(model, tight(1.0));
  Silent x;
  sim.set_exchange(&x);
  ASSERT_EQ(sim.run().end, solve::RunEnd::Completed);
  EXPECT_EQ(x.times.size(), 5u);
  EXPECT_EQ(sim.stats().event_exchanges, 0);
}
