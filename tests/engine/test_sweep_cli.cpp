// `bondsim sweep`: every combination of the swept parameters as an independent run, one
// CSV each equal (byte for byte) to the single run with the same --set; the summary;
// --emit-jobs; a failing run and a bad --set.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/engine/process.h"

namespace bondsim::test {
namespace {

const std::string kExe = BONDSIM_EXE;
const std::string kModel = std::string(BONDSIM_ENGINE_MODELS) + "/msd_free.bgm";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Sweep, EachCsvEqualsTheSingleRun) {
  const auto dir = scratch_dir() / "sweep";
  std::filesystem::remove_all(dir);
  const Finished f = run({kExe, "sweep", kModel, "--set", "k=40:60:3", "--set", "c=0.5,0.8", "--out", dir.string(),
                          "--jobs", "2", "--t-end", "1"},
                         "sweep");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::vector<std::string> summary = lines(slurp(dir / "summary.csv"));
  ASSERT_EQ(summary.size(), 7u);
  EXPECT_EQ(summary[0], "run,csv,exit_status,k,c");
  EXPECT_EQ(summary[1], "1,run_0001.csv,0,40,0.5");
  EXPECT_EQ(summary[4], "4,run_0004.csv,0,50,0.8");
  EXPECT_EQ(summary[6], "6,run_0006.csv,0,60,0.8");
  const char* k[] = {"40", "40", "50", "50", "60", "60"};
  const char* c[] = {"0.5", "0.8", "0.5", "0.8", "0.5", "0.8"};
  for (int i = 0; i < 6; ++i) {
    const auto single = scratch_dir() / ("single_" + std::to_string(i) + ".csv");
    const Finished s = run({kExe, "run", kModel, "--set", std::string("k=") + k[i], "--set", std::string("c=") + c[i],
                            "--t-end", "1", "--out", single.string()},
                           "single");
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const std::string swept = slurp(dir / ("run_000" + std::to_string(i + 1) + ".csv"));
    EXPECT_GT(swept.size(), 1000u);
    EXPECT_EQ(swept, slurp(single)) << i;
  }
}

TEST(Sweep, EmitJobsPrintsOneCommandPerRun) {
  const auto dir = scratch_dir() / "emit dir";
  const Finished f = run({kExe, "sweep", kModel, "--set", "k=1e5:1e6:10", "--out", dir.string(), "--emit-jobs"}, "emit");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::vector<std::string> cmds = lines(f.out);
  ASSERT_EQ(cmds.size(), 10u);
  EXPECT_EQ(cmds[0], kExe + " run " + kModel + " --set k=1e+05 --out '" + (dir / "run_0001.csv").string() + "'");
  EXPECT_NE(cmds[9].find("--set k=1e+06 --out"), std::string::npos);
  EXPECT_NE(cmds[1].find("--set k=2e+05 --out"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir));  // nothing run
}

TEST(Sweep, FailedRunsAreInTheSummary) {
  const auto dir = scratch_dir() / "sweep_fail";
  std::filesystem::remove_all(dir);
  const Finished f = run({kExe, "sweep", kModel, "--set", "k=50", "--set", "nothing=1,2", "--out", dir.string()}, "fail");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("2 of 2 runs failed"), std::string::npos) << f.err;
  const std::vector<std::string> summary = lines(slurp(dir / "summary.csv"));
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(summary[1], "1,run_0001.csv,1,50,1");
  EXPECT_NE(slurp(dir / "run_0001.log").find("--set nothing"), std::string::npos);
}

TEST(Sweep, BadSetIsAnError) {
  const Finished f = run({kExe, "sweep", kModel, "--set", "k=1:2", "--out", (scratch_dir() / "x").string()}, "bad");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("--set k=1:2: found a range without 3 parts, expected LO:HI:N"), std::string::npos) << f.err;
}

}  // namespace
}  // namespace bondsim::test
