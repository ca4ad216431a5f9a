// `bondsim run` and `check` on models that cannot be run to the end, and on bad usage:
// every failure names where (FILE:LINE:COL of the equation) and when (the solver's
// time), and ends the process with a documented exit code instead of hanging.
#include <gtest/gtest.h>

#include "tests/engine/process.h"

using namespace bondsim::test;

namespace {
const std::string kExe = BONDSIM_EXE;
std::string model(const std::string& name) { return std::string(BONDSIM_ENGINE_MODELS) + "/" + name; }
std::string csv(const std::string& tag) { return (scratch_dir() / (tag + ".csv")).string(); }
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(CliRunErrors, NanResidualNamesItsEquationAndTime) {
  const Finished f = run({kExe, "run", model("nan_at_runtime.bgm"), "--out", csv("nan")}, "nan");
  EXPECT_EQ(f.exit_code, 1) << f.err;
  // sqrt(1 - t) is NaN from t = 1 s on; the equation that went NaN is named.
  EXPECT_TRUE(has(f.err, "nan_at_runtime.bgm:")) << f.err;
  EXPECT_TRUE(has(f.err, " is nan at t = 1")) << f.err;
  EXPECT_TRUE(has(f.err, "bondsim: error: ")) << f.err;
}

TEST(CliRunErrors, InitialisationFailureNamesItsEquationAndTime) {
  const Finished f = run({kExe, "run", model("infinite_at_start.bgm"), "--out", csv("init")}, "init");
  EXPECT_EQ(f.exit_code, 1) << f.err;
  // r's law f = 1/e is inf at e = 0.
  EXPECT_TRUE(has(f.err, "infinite_at_start.bgm:6:3: equation of r")) << f.err;
  EXPECT_TRUE(has(f.err, "is -inf at t = 0 s")) << f.err;
  EXPECT_TRUE(has(f.err, "no consistent initial values at t = 0 s")) << f.err;
}

TEST(CliRunErrors, SingularSourceStagnatesWithAnError) {
  const Finished f = run({kExe, "run", model("singular_source.bgm"), "--out", csv("singular")}, "singular");
  EXPECT_EQ(f.exit_code, 1) << f.err;
  // The steps collapse towards t = 0.5 s: the error gives the solver's time there and
  // the unknown with the largest error estimate, in its equation.
  EXPECT_TRUE(has(f.err, "the run stagnates at t = 0.5 s")) << f.err;
  EXPECT_TRUE(has(f.err, "largest error estimates: c.q (")) << f.err;
  EXPECT_TRUE(has(f.err, "singular_source.bgm:")) << f.err;
}

TEST(CliRunErrors, StepBudgetEndsTheRun) {
  const Finished f = run({kExe, "run", model("msd_free.bgm"), "--max-steps", "100", "--out", csv("budget")},
                         "budget");
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_TRUE(has(f.err, "step budget of 100 steps (--max-steps) used up at t = ")) << f.err;
  EXPECT_TRUE(has(f.err, "largest error estimates: ")) << f.err;
}

TEST(CliRunErrors, NegativeToleranceIsPrintedAsWritten) {
  const Finished f = run({kExe, "run", model("msd_free.bgm"), "--rtol", "-1e-12", "--out", csv("rtol")}, "rtol");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_TRUE(has(f.err, "rtol: -1e-12, expected a positive number")) << f.err;
}

TEST(CliRunErrors, UsageErrorsExitWithTwo) {
  const Finished none = run({kExe, "run"}, "usage_none");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  const Finished bogus = run({kExe, "run", model("msd_free.bgm"), "--out", csv("usage"), "--bogus"}, "usage_bogus");
  EXPECT_EQ(bogus.exit_code, 2) << bogus.err;
  const Finished sub = run({kExe, "frobnicate"}, "usage_sub");
  EXPECT_EQ(sub.exit_code, 2) << sub.err;
  const Finished help = run({kExe, "run", "--help"}, "usage_help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
}

TEST(CliRunErrors, PlotSaysErrorOnce) {
  const std::string out = csv("plot_src");
  ASSERT_EQ(run({kExe, "run", model("msd_free.bgm"), "--t-end", "0.1", "--out", out}, "plot_src").exit_code, 0);
  const Finished f = run({kExe, "plot", out, "no_such_column"}, "plot_once");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_TRUE(has(f.err, ":1:1: error: no column 'no_such_column'")) << f.err;
  EXPECT_EQ(f.err.find("error:"), f.err.rfind("error:")) << f.err;
}

TEST(CliRunErrors, CheckPrintsShortestNumbersAndWarnsOfAnEmptyModel) {
  const Finished f = run({kExe, "check", model("empty_model.bgm")}, "check_empty");
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_TRUE(has(f.out, "  tenth = 0.1\n")) << f.out;
  EXPECT_TRUE(has(f.err, "bondsim: warning: model empty_model is empty")) << f.err;
}

TEST(CliRunErrors, ConflictingInitialFlowsPointAtTheirF0) {
  const Finished f = run({kExe, "check", model("conflicting_f0.bgm")}, "check_f0");
  EXPECT_EQ(f.exit_code, 0) << f.err;
  // One of the two f0 arguments (line 6 or 7, column 11), not the bonds (lines 9, 10).
  const bool at_a = has(f.err, "conflicting_f0.bgm:6:11: initial value ");
  const bool at_b = has(f.err, "conflicting_f0.bgm:7:11: initial value ");
  EXPECT_TRUE(at_a || at_b) << f.err;
  EXPECT_TRUE(has(f.err, "is not kept")) << f.err;
}

TEST(CliRunErrors, FrictionWithoutAConsistentModeEndsAtTheStop) {
  const Finished f = run({kExe, "run", model("coulomb_held.bgm"), "--out", csv("held")}, "held");
  EXPECT_EQ(f.exit_code, 1) << f.err;
  // The stop: t = m v0 / (Ff + F) = 16/3 s.
  EXPECT_TRUE(has(f.err, "event iteration did not settle at t = 5.333333333 s: ")) << f.err;
  EXPECT_TRUE(has(f.err, "coulomb_held.bgm:12:3: (mass.f")) << f.err;
  EXPECT_TRUE(has(f.err, "keep switching")) << f.err;
}
