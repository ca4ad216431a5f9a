// `invariant`: a point turning on the unit circle, x' = -w y, y' = w x, whose radius the
// equations keep and the integration lets drift; declared invariant, the solver puts the
// states back on the circle after every step.  And the errors of a wrong invariant.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/engine/engine_run.h"

namespace bondsim::test {
namespace {

const char* kCircle =
    "model circle {\n"
    "  parameter w = 2;\n"
    "  state x = 1;\n"
    "  state y = 0;\n"
    "  equation der(x) = -w * y;\n"
    "  equation der(y) = w * x;\n"
    "  invariant x * x + y * y = 1;\n"
    "  output x_m = x;\n"
    "  output r_m = sqrt(x * x + y * y);\n"
    "}\n";

// Largest |radius - 1| over the rows of 100 turns at rtol 1e-6, with the projection
// after every step on or off.
double radius_error(bool project, solve::RunStats& stats) {
  const graph::LoadedModel lm = graph::load_model_text(kCircle, "circle.bgm", {});
  const dae::CompiledDae model(dae::analyse(lm.system));
  solve::SolverOptions opt;
  opt.t_end = 100 * M_PI;
  opt.output_interval = 0.01;
  opt.rtol = 1e-6;
  opt.atol = 1e-8;
  opt.project_steps = project;
  solve::Simulator sim(model, opt);
  Recorder rec;
  sim.add_observer(rec);
  EXPECT_EQ(sim.run().end, solve::RunEnd::Completed);
  stats = sim.stats();
  return max_error(rec, "r_m", [](double) { return 1.0; });
}

TEST(Invariants, ProjectionKeepsTheRadius) {
  solve::RunStats on, off;
  const double with = radius_error(true, on), without = radius_error(false, off);
  std::printf("circle, 100 turns at rtol 1e-6: |r - 1| %.3e projected, %.3e not (%ld steps projected)\n", with,
              without, on.projected_steps);
  // Without the projection the radius drifts with the global error (measured 2.8e-4);
  // with it, rows stay within the interpolant's error of the circle (measured 3.2e-8):
  // bound 2e-7, three decades below the drift.  The step ends are projected once their
  // residual passes atol (1e-8), down to 0.1 atol: measured at most 8e-9, bound 2 atol.
  EXPECT_GT(without, 1e-5);
  EXPECT_LE(with, 2e-7);
  EXPECT_GT(on.projected_steps, 0);
  EXPECT_EQ(off.projected_steps, 0);
  EXPECT_LE(on.constraint_drift, 2e-8);
}

std::string load_error(const std::string& text) {
  try {
    const graph::LoadedModel lm = graph::load_model_text(text, "i.bgm", {});
    const dae::CompiledDae model(dae::analyse(lm.system));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Invariants, GivenMustNameAState) {
  const std::string e = load_error(
      "model m {\n  parameter k = 1;\n  state x = 1;\n  state y = 0;\n  equation der(x) = -y;\n"
      "  equation der(y) = x;\n  invariant x * x + y * y = 1 given k;\n}\n");
  EXPECT_NE(e.find("i.bgm:7:37:"), std::string::npos) << e;
  EXPECT_NE(e.find("after 'given'"), std::string::npos) << e;
}

TEST(Invariants, AnAlgebraicUnknownIsRejected) {
  // v is determined by an equation (v = 2 x), not integrated: the projection cannot keep
  // both the invariant and v's equation by moving the states alone.
  const std::string e = load_error(
      "model m {\n  state x = 1;\n  variable v = 0;\n  equation v * v * v = 8 * x * x * x;\n"
      "  equation der(x) = -x;\n  invariant v = 2 * x;\n}\n");
  EXPECT_NE(e.find("i.bgm:6:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("in an invariant"), std::string::npos) << e;
}

}  // namespace
}  // namespace bondsim::test
