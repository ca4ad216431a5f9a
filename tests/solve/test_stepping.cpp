// Stepwise runs (Simulator::start / advance_to, what an FMU's fmi2DoStep drives): the
// same steps as run(), inputs changed between calls, snapshots restored.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

solve::SolverOptions options(double t_end, double dt) {
  solve::SolverOptions o;
  o.t_end = t_end;
  o.output_interval = dt;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

// A mass dropped onto a compliant ground (an event at every landing and take-off).
dae::System bouncing_mass() {
  SystemBuilder b;
  const ExprId x = b.unknown("x", 1.0, true), v = b.unknown("v", 0.0, true);
  const ExprId Fc = b.unknown("Fc");
  b.eq(b.der(x), v);
  b.eq(b.der(v), b.add(b.c(-9.81), Fc));
  b.eq(Fc, b.select(b.bin(Op::Lt, x, b.c(0.0)), b.mul(b.c(-1e4), x), b.c(0.0)), "ground");
  b.output("x_m", x);
  b.output("v_mps", v);
  return b.take();
}

}  // namespace

TEST(Stepping, TakesTheStepsOfAWholeRun) {
  const dae::CompiledDae model(dae::analyse(bouncing_mass()));
  const double dt = 0.001, t_end = 1.5;
  solve::Simulator whole(model, options(t_end, dt));
  Recorder rec;
  whole.add_observer(rec);
  ASSERT_EQ(whole.run().end, solve::RunEnd::Completed);
  ASSERT_GE(rec.events.size(), 3u);

  solve::Simulator stepped(model, options(t_end, dt));
  stepped.start();
  ASSERT_EQ(stepped.outputs()[0], rec.rows[0][0]);
  // The same grid, the same stop time and the same first-step targets after every
  // restart: the same IDA steps, so every row is the same number, events included.
  for (std::size_t k = 1; k < rec.t.size(); ++k) {
    stepped.advance_to(rec.t[k]);
    ASSERT_EQ(stepped.time(), rec.t[k]);
    ASSERT_EQ(stepped.outputs()[0], rec.rows[k][0]) << "t=" << rec.t[k];
    ASSERT_EQ(stepped.outputs()[1], rec.rows[k][1]) << "t=" << rec.t[k];
  }
  EXPECT_EQ(stepped.stats().events, whole.stats().events);
  EXPECT_THROW(stepped.advance_to(1.0), std::runtime_error);  // backwards
}

TEST(Stepping, AnInputChangedBetweenStepsActsFromThatTime) {
  // x' = u: u = 0 until t = 0.25, then 2 (set between two calls), so x = 2 (t - 0.25).
  SystemBuilder b;
  const ExprId x = b.unknown("x", 0.0, true);
  const ExprId u = b.input("u", 0.0);
  b.eq(b.der(x), u);
  b.output("x_m", x);
  const dae::CompiledDae model(dae::analyse(b.take()));
  solve::Simulator sim(model, options(1.0, 0.01));
  sim.start();
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.01 * k;
    if (k == 26) {
      sim.inputs()[0] = 2.0;
      sim.inputs_changed();
    }
    sim.advance_to(t);
    const double exact = t <= 0.25 + 1e-12 ? 0.0 : 2.0 * (t - 0.25);
    // x is a polynomial of degree 1: BDF integrates it exactly up to rounding and the
    // Newton tolerance (measured 4e-16).
    ASSERT_NEAR(sim.outputs()[0], exact, 1e-12) << "t=" << t;
  }
}

TEST(Stepping, ASnapshotRestoredRepeatsTheRunFromThere) {
  const dae::CompiledDae model(dae::analyse(bouncing_mass()));
  solve::Simulator sim(model, options(1.5, 0.001));
  sim.start();
  sim.advance_to(0.3);
  const solve::Simulator::Snapshot at_03 = sim.snapshot();
  sim.advance_to(1.2);  // through the landing at 0.4515 s and the take-off after it
  const double x_first = sim.outputs()[0], v_first = sim.outputs()[1];

  // Restored into another simulator of the same model: the run from 0.3 s restarts there,
  // so its steps differ from the first run's, by the integration error only (rtol 1e-10
  // on values of order 1-4 through two events; measured 1.3e-9 m and 2.6e-8 m/s).
  solve::Simulator other(model, options(1.5, 0.001));
  solve::Simulator again(model, options(1.5, 0.001));
  again.start();
  again.advance_to(0.3);
  other.restore(at_03);
  EXPECT_EQ(other.time(), 0.3);
  EXPECT_EQ(other.outputs()[0], again.outputs()[0]);  // the outputs at the restored time
  EXPECT_EQ(other.outputs()[1], again.outputs()[1]);
  other.advance_to(1.2);
  EXPECT_NEAR(other.outputs()[0], x_first, 1e-8);
  EXPECT_NEAR(other.outputs()[1], v_first, 1e-7);
  EXPECT_GE(other.stats().events, 2);

  solve::Simulator::Snapshot wrong = at_03;
  wrong.y.pop_back();
  EXPECT_THROW(other.restore(wrong), std::runtime_error);
}
