// Initialisation in whole runs: a quarter car started in its steady state (the static
// deflections by hand) and a mass-spring started from an initial equation.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

namespace bondsim::test {
namespace {

TEST(InitialConditions, SteadyStartGivesTheStaticDeflection) {
  const EngineRun r = run_model("quarter_car_static.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed) << r.outcome.message;
  const double g = 9.81, ms = 400, mu = 40, ks = 2e4, kt = 2e5;
  const double spring = ms * g / ks, tyre = (ms + mu) * g / kt;
  // The start solves a linear system (1.4e-16 relative measured); the run then stays at
  // rest: the solution is an equilibrium, IDA keeps it to rounding (3e-17 m measured).
  EXPECT_NEAR(r.rec.at(0, "spring_m"), spring, 1e-14);
  EXPECT_NEAR(r.rec.at(0, "tyre_m"), tyre, 1e-14);
  EXPECT_LT(max_error(r.rec, "spring_m", [&](double) { return spring; }), 1e-12);
  EXPECT_LT(max_error(r.rec, "tyre_m", [&](double) { return tyre; }), 1e-12);
  EXPECT_LT(max_error(r.rec, "vb_mps", [](double) { return 0.0; }), 1e-12);
}

TEST(InitialConditions, InitialEquationReplacesAStartValue) {
  const EngineRun r = run_model("msd_initial.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed) << r.outcome.message;
  const double m = 2, k = 50, w = std::sqrt(k / m), x0 = 5 / k, v0 = 0.5;
  EXPECT_NEAR(r.rec.at(0, "x_m"), x0, 1e-15);
  // IDA at rtol 1e-10 over 5 s (four periods): 1.2e-9 measured; 5e-9.
  EXPECT_LT(max_error(r.rec, "x_m", [&](double t) { return x0 * std::cos(w * t) + v0 / w * std::sin(w * t); }), 5e-9);
}

// A stepwise run (Simulator::start / advance_to, what an FMU's fmi2DoStep drives) solves
// the same initial equations: its rows are the whole run's, bit for bit.
TEST(InitialConditions, SteppedRunStartsFromTheInitialEquations) {
  const graph::LoadedModel lm = graph::load_model(model_path("msd_initial.bgm"), {});
  const dae::CompiledDae model(dae::analyse(lm.system));
  solve::SolverOptions opt;
  opt.t_end = 1.0;
  opt.output_interval = 0.01;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  solve::Simulator whole(model, opt);
  Recorder rec;
  whole.add_observer(rec);
  ASSERT_EQ(whole.run().end, solve::RunEnd::Completed);
  const std::size_t x = rec.column("x_m");
  ASSERT_LT(x, rec.columns.size());
  EXPECT_NEAR(rec.rows[0][x], 5.0 / 50.0, 1e-15);  // x0 from the initial equation, not the start value

  solve::Simulator stepped(model, opt);
  stepped.start();
  ASSERT_EQ(stepped.outputs()[x], rec.rows[0][x]);
  for (std::size_t k = 1; k < rec.t.size(); ++k) {
    stepped.advance_to(rec.t[k]);
    ASSERT_EQ(stepped.outputs()[x], rec.rows[k][x]) << "t=" << rec.t[k];
  }
}

std::string run_error(const std::string& text) {
  const graph::LoadedModel lm = graph::load_model_text(text, "i.bgm", {});
  const dae::CompiledDae model(dae::analyse(lm.system));
  solve::SolverOptions opt;
  opt.t_end = 1;
  opt.output_interval = 0.1;
  solve::Simulator sim(model, opt);
  return sim.run().message;
}

TEST(InitialConditions, CountsMustAgree) {
  // Two states read, one initial equation: which start value to drop is not determined.
  EXPECT_EQ(run_error("model m {\n  state x = 1;\n  state y = 2;\n  equation der(x) = y;\n  equation der(y) = -x;\n"
                      "  initial equation x = y;\n}\n")
                .substr(0, 72),
            "i.bgm:6:3: found 1 initial equation(s) reading 2 state(s) (x, y), expect");
}

}  // namespace
}  // namespace bondsim::test
