// Streaming mode and TCP with the real programs.  In streaming mode the dynamics does not
// wait for each PROBE; replies are matched by sequence number and every row is held until
// the reply of its own exchange is in (received_columns.h).  So where the received values
// only feed result columns (as in the paper's models), the streaming CSV must equal the
// lock-step one byte for byte; over TCP too.

#include <gtest/gtest.h>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

std::string run_against(const ct::TempDir& d, const std::string& tag, const std::vector<std::string>& serve_args,
                        const std::vector<std::string>& run_args, const std::string& endpoint_of_ready) {
  auto serve = ct::start_serve(d, tag + "-serve", serve_args);
  std::string endpoint = endpoint_of_ready;
  if (endpoint.empty()) {  // TCP: the port the server chose, from its "ready tcp PORT" line
    const std::string out = serve->out();
    endpoint = "127.0.0.1:" + out.substr(out.find("ready tcp ") + 10, out.find('\n') - out.find("ready tcp ") - 10);
  }
  std::vector<std::string> args = run_args;
  args.insert(args.end(), {"--visual", endpoint, "--out", d / (tag + ".csv")});
  auto run = ct::start_bondsim(d, tag, args);
  EXPECT_EQ(run->exit_code(), 0) << run->err();
  EXPECT_EQ(serve->exit_code(), 0) << serve->err();
  return ct::slurp(d / (tag + ".csv"));
}

}  // namespace

TEST(CosimStreaming, SameRowsAsLockStepOverPipesAndTcp) {
  ct::TempDir d;
  const std::string script = ct::project_path("scripts/abb_irb1600_12.scn");
  const std::vector<std::string> model{"run", ct::project_path("models/abb_irb1600"), "--t-end", "3"};
  const std::string p1 = ct::unique_pipe("lock"), p2 = ct::unique_pipe("stream");
  const std::string lock = run_against(d, "lock", {script, "--pipe", p1}, model, p1);
  std::vector<std::string> streaming = model;
  streaming.insert(streaming.end(), {"--exchange", "streaming", "--window", "16"});
  const std::string stream = run_against(d, "stream", {script, "--pipe", p2}, streaming, p2);
  const std::string tcp = run_against(d, "tcp", {script, "--listen", "0"}, streaming, "");
  ASSERT_GT(lock.size(), 100000u);
  EXPECT_EQ(lock.find("nan"), std::string::npos);  // every row has its reply
  EXPECT_TRUE(lock == stream) << "streaming rows differ from lock-step rows";
  EXPECT_TRUE(lock == tcp) << "streaming rows over TCP differ from lock-step rows";
}

TEST(CosimStreaming, WithoutAVisualizerTheReceivedColumnsAreNaN) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "alone",
                               {"run", ct::project_path("models/impact_pendulum"), "--t-end", "0.1", "--out",
                                d / "alone.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  const auto t = bondsim::plot::read_csv(d / "alone.csv");
  ASSERT_EQ(t.rows(), 101u);
  for (const char* c : {"Point1_x_mm", "Point1_y_mm", "Point1_z_mm"})
    for (double v : t.columns[ct::column(t, c)]) EXPECT_TRUE(std::isnan(v)) << c;
  for (double v : t.columns[ct::column(t, "tip_x_mm")]) EXPECT_TRUE(std::isfinite(v));
}
