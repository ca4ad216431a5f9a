// `bondsim run --set path=EXPR` (an expression of the parameters declared before it)
// and `--events FILE.csv` (time, where the relation is written, the relation, its
// direction), through the program.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/process.h"

using namespace bondsim::test;

namespace {
const std::string kExe = BONDSIM_EXE;
std::string model(const std::string& name) { return std::string(BONDSIM_ENGINE_MODELS) + "/" + name; }
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(CliSet, ValueMayBeAnExpressionOfEarlierParameters) {
  const auto csv = scratch_dir() / "set_expr.csv";
  // msd_free: m = 2, k = 50, x0 = 0.1; k = 40 m = 80 gives the spring force k x0 = 8.
  const Finished f = run({kExe, "run", model("msd_free.bgm"), "--t-end", "0.1", "--set", "k=40*m", "--out",
                          csv.string()},
                         "set_expr");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto rows = lines(slurp(csv));
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[1], "0,0.1,0.5,8");
}

TEST(CliSet, ExpressionErrorsPointIntoTheOption) {
  const auto csv = (scratch_dir() / "set_bad.csv").string();
  const Finished unknown = run({kExe, "run", model("msd_free.bgm"), "--set", "k=2*mm", "--out", csv}, "set_unknown");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_TRUE(has(unknown.err, "--set k:1:3: error: found unknown name 'mm'")) << unknown.err;
  // m is declared before k: k is not yet bound when m is.
  const Finished later = run({kExe, "run", model("msd_free.bgm"), "--set", "m=k/25", "--out", csv}, "set_later");
  EXPECT_EQ(later.exit_code, 1);
  EXPECT_TRUE(has(later.err, "--set m:1:1: error: found parameter 'k' before its definition")) << later.err;
  const Finished inf = run({kExe, "run", model("msd_free.bgm"), "--set", "k=1/0", "--out", csv}, "set_inf");
  EXPECT_EQ(inf.exit_code, 1);
  EXPECT_TRUE(has(inf.err, "found --set k = inf, expected a finite number")) << inf.err;
  const Finished nan = run({kExe, "run", model("msd_free.bgm"), "--set", "k=nan", "--out", csv}, "set_nan");
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_TRUE(has(nan.err, "expected a finite number")) << nan.err;
}

TEST(CliEvents, EachEventHasItsTimeLocationRelationAndDirection) {
  const auto csv = scratch_dir() / "events_run.csv", ev = scratch_dir() / "events.csv";
  const Finished f = run({kExe, "run", model("bouncing_mass.bgm"), "--out", csv.string(), "--events", ev.string()},
                         "events");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto rows = lines(slurp(ev));
  ASSERT_EQ(rows.size(), 5u);  // the header and the four contact events
  EXPECT_EQ(rows[0], "t_s,location,relation,direction");
  const std::string where = "\"" + model("bouncing_mass.bgm") + ":12:3\",\"(height.q < 0)\",";
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_TRUE(has(rows[i], where)) << rows[i];
    EXPECT_TRUE(rows[i].ends_with(i % 2 ? ",became true" : ",became false")) << rows[i];
  }
  // The first contact of the drop from 1 m: t = sqrt(2 h / g), to the root finder's
  // accuracy and the integration error of x (rtol 1e-10): as in BouncingMass, 1e-8 s.
  EXPECT_NEAR(std::stod(rows[1].substr(0, rows[1].find(','))), std::sqrt(2 / 9.81), 1e-8);
}
