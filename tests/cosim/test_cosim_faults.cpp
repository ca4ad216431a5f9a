// Faults with real processes (docs/cosimulation.md, "Faults"): each side killed with
// SIGKILL mid-run, a visualizer that stops answering, no visualizer at all, one that
// serves another robot, and what each side says and keeps.
//
// "Notices within a second" is checked without timing assertions on the machine's
// speed: the reply timeout is set far beyond the test's patience (--visual-timeout 60),
// so a run that ends at all before it noticed the loss from the end of the stream, not
// by waiting.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;
using std::chrono::milliseconds;

namespace {

const std::string kIrbModel = ct::project_path("models/abb_irb1600");
const std::string kIrbScript = ct::project_path("scripts/abb_irb1600_12.scn");

// Long enough (250 s of simulated time: several seconds of wall time) that a kill
// always lands mid-run.
const std::vector<std::string> kLongIrbRun{"run", kIrbModel, "--t-end", "250"};
// Mid-run: the run has written this many rows (a condition on the run itself, where a
// progress line after a second of wall time raced runs faster or slower than that).
constexpr std::size_t kMidRunRows = 100;

pid_t visualizer_pid(const std::string& err) {
  const auto at = err.find("started bondsim-visual (pid ");
  if (at == std::string::npos) return -1;
  return static_cast<pid_t>(std::stol(err.substr(at + 28)));
}

// Every row complete, on the 1 ms grid from 0 without a gap, Point1 a number wherever
// the visualizer was there; returns the rows.
std::size_t check_rows(const bondsim::plot::CsvTable& t, std::size_t finite_rows) {
  EXPECT_FALSE(t.dropped_incomplete_row);
  const std::size_t ts = ct::column(t, "t_s"), px = ct::column(t, "Point1_x_mm");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_NEAR(t.columns[ts][r], 0.001 * static_cast<double>(r), 1e-9) << "row " << r;
    if (r < finite_rows) {
      EXPECT_TRUE(std::isfinite(t.columns[px][r])) << "row " << r;
    }
  }
  return t.rows();
}

// The simulated time a message names: "... at t = 12.345 s ...".
double time_in(const std::string& text, const std::string& after) {
  const auto at = text.find(after);
  if (at == std::string::npos) return -1.0;
  return std::stod(text.substr(at + after.size()));
}

bool pipe_files_left(const std::string& err) {
  const auto at = err.find("on pipe '");
  if (at == std::string::npos) return false;
  const std::string name = err.substr(at + 9, err.find('\'', at + 9) - at - 9);
  const auto dir_at = err.find("(/", at);
  const std::string dir = err.substr(dir_at + 1, err.find(')', dir_at) - dir_at - 1);
  for (const char* ext : {".c2s", ".s2c", ".lock", ".client"})
    if (std::filesystem::exists(dir + "/" + name + ext)) return true;
  return false;
}

}  // namespace

TEST(CosimFaults, VisualizerKilledStopsTheRunWithEveryRowWritten) {
  ct::TempDir d;
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--with-visual", kIrbScript, "--visual-timeout", "60", "--out", d / "r.csv"});
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", kMidRunRows, milliseconds(60000))) << run->err();
  const pid_t visual = visualizer_pid(run->err());
  ASSERT_GT(visual, 0) << run->err();
  ::kill(visual, SIGKILL);
  const int code = run->exit_code(milliseconds(30000));  // far less than the 60 s timeout
  const std::string err = run->err();
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("error: lost the visualizer at t = "), std::string::npos) << err;
  // Noticed from the pipe, not by the 60 s timeout: the dead peer shows as end of stream
  // while we wait for a PROBE, or as EPIPE when the kill lands between a PROBE and the
  // next STATE (a race the test cannot order); both say the server closed or died.
  EXPECT_NE(err.find("closed the connection or died ("), std::string::npos) << err;
  EXPECT_TRUE(err.find("(end of stream)") != std::string::npos || err.find("(Broken pipe)") != std::string::npos)
      << err;
  EXPECT_EQ(err.find("no answer from"), std::string::npos) << err;
  EXPECT_NE(err.find("was killed by SIGKILL"), std::string::npos) << err;
  const double lost_at = time_in(err, "lost the visualizer at t = ");
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  const std::size_t rows = check_rows(t, t.rows());
  // Every row before the failed exchange, and the message says how many.
  EXPECT_NEAR(0.001 * static_cast<double>(rows), lost_at, 1e-9) << err;
  EXPECT_NE(err.find(std::to_string(rows) + " rows written to "), std::string::npos) << err;
  EXPECT_FALSE(pipe_files_left(err)) << "the dead visualizer's FIFOs are left behind";
}

// Streaming: the rows whose replies were still in flight (at most the window) are
// written too, with NaN received columns.
TEST(CosimFaults, VisualizerKilledInStreamingModeStopsTheRun) {
  ct::TempDir d;
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--with-visual", kIrbScript, "--exchange", "streaming", "--window", "32",
                           "--visual-timeout", "60", "--out", d / "r.csv"});
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", kMidRunRows, milliseconds(60000))) << run->err();
  ::kill(visualizer_pid(run->err()), SIGKILL);
  EXPECT_EQ(run->exit_code(milliseconds(30000)), 1) << run->err();
  EXPECT_NE(run->err().find("error: lost the visualizer at t = "), std::string::npos) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  const std::size_t px = ct::column(t, "Point1_x_mm");
  std::size_t finite = 0;
  while (finite < t.rows() && std::isfinite(t.columns[px][finite])) ++finite;
  check_rows(t, finite);
  EXPECT_GT(finite, 0u);
  EXPECT_LE(t.rows() - finite, 32u);  // unanswered: at most the window
  for (std::size_t r = finite; r < t.rows(); ++r) EXPECT_TRUE(std::isnan(t.columns[px][r])) << "row " << r;
}

TEST(CosimFaults, VisualizerKilledAndTheRunContinues) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run",
                               {"run", kIrbModel, "--t-end", "60", "--with-visual", kIrbScript, "--visual-timeout",
                                "60", "--on-visual-loss", "continue", "--out", d / "r.csv"});
  // Mid-run is when rows are being written: lock-step, they cannot all be written before
  // the visualizer has answered 60000 exchanges (over a second), so a first row is a
  // condition, where a progress line (printed after a second of wall time) raced a run
  // that ended sooner.
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", 1, milliseconds(60000))) << run->err();
  ::kill(visualizer_pid(run->err()), SIGKILL);
  ASSERT_EQ(run->exit_code(milliseconds(120000)), 0) << run->err();
  const std::string err = run->err();
  EXPECT_NE(err.find("warning: lost the visualizer at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("continuing without it"), std::string::npos) << err;
  const double lost_at = time_in(err, "lost the visualizer at t = ");
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  const std::size_t lost_row = static_cast<std::size_t>(std::lround(lost_at * 1000.0));
  EXPECT_EQ(check_rows(t, lost_row), 60001u);
  // NaN from the loss on, numbers in every other column.
  const std::size_t px = ct::column(t, "Point1_x_mm"), tip = ct::column(t, "tip_x_mm");
  for (std::size_t r = lost_row; r < t.rows(); ++r) {
    EXPECT_TRUE(std::isnan(t.columns[px][r])) << "row " << r;
    EXPECT_TRUE(std::isfinite(t.columns[tip][r])) << "row " << r;
  }
}

TEST(CosimFaults, DynamicsKilledTheVisualizerKeepsItsFramesAndFails) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("dyn-killed");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe, "--frames", d / "frames", "--size", "32x24"});
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--visual", pipe, "--out", d / "r.csv"});
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", kMidRunRows, milliseconds(60000))) << run->err();
  run->kill(SIGKILL);
  const int code = serve->exit_code(milliseconds(30000));
  const std::string err = serve->err();
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("session 1 ended (peer lost)"), std::string::npos) << err;
  EXPECT_NE(err.find("the frames written are kept"), std::string::npos) << err;
  const std::size_t frames = ct::count_frames(d / "frames");
  EXPECT_GT(frames, 0u);
  EXPECT_NE(err.find(std::to_string(frames) + " frames in "), std::string::npos) << err;
  // Whole files only (written atomically): every one is a complete PNG.
  for (const auto& e : std::filesystem::directory_iterator(d / "frames")) {
    const std::string bytes = ct::slurp(e.path());
    ASSERT_GT(bytes.size(), 20u) << e.path();
    EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), std::string("IEND", 4)) << e.path();
  }
}

TEST(CosimFaults, DynamicsKilledAPersistentVisualizerServesTheNextClient) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("persist");
  auto serve = ct::start_serve(d, "serve",
                               {kIrbScript, "--pipe", pipe, "--persist", "--frames", d / "frames", "--size", "32x24"});
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--visual", pipe, "--out", d / "r1.csv"});
  auto first = ct::start_bondsim(d, "first", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*first, d / "r1.csv", kMidRunRows, milliseconds(60000))) << first->err();
  first->kill(SIGKILL);
  ASSERT_TRUE(serve->wait_for_output("waiting for the next client", milliseconds(30000), true)) << serve->err();
  EXPECT_FALSE(serve->wait(milliseconds(0))) << "a persistent visualizer exited: " << serve->err();
  auto second = ct::start_bondsim(d, "second", {"run", kIrbModel, "--t-end", "0.2", "--visual", pipe, "--out", d / "r2.csv"});
  ASSERT_EQ(second->exit_code(), 0) << second->err();
  ASSERT_TRUE(serve->wait_for_output("session 2 ended (bye)", milliseconds(30000), true)) << serve->err();
  EXPECT_GT(ct::count_frames(d / "frames"), 0u);          // the first session's, kept
  EXPECT_EQ(ct::count_frames(d / "frames/session_2"), 5u);  // 0.2 s at 25 fps
  EXPECT_FALSE(serve->wait(milliseconds(0)));
  serve->kill(SIGTERM);
  EXPECT_TRUE(serve->wait(milliseconds(10000)));
}

// Ctrl-C reaches only the dynamics (the visualizer has a process group of its own): the
// run stops at a clean point and ends the session with BYE, so the visualizer finishes
// its frames and exits 0.
TEST(CosimFaults, InterruptedRunEndsTheSessionCleanly) {
  ct::TempDir d;
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--with-visual", kIrbScript, "--frames", d / "frames", "--size", "32x24", "--out",
                           d / "r.csv"});
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", kMidRunRows, milliseconds(60000))) << run->err();
  run->kill(SIGINT);
  EXPECT_EQ(run->exit_code(milliseconds(60000)), 128 + SIGINT) << run->err();
  const std::string err = run->err();
  EXPECT_NE(err.find("said BYE after "), std::string::npos) << err;
  EXPECT_NE(err.find("exited with status 0"), std::string::npos) << err;
  EXPECT_NE(err.find("bondsim: interrupted by SIGINT at t = "), std::string::npos) << err;
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  check_rows(t, t.rows());
  // The frames of [0, t_last): one per 40 ms of the rows written, counted in whole
  // milliseconds (the rows are on the 1 ms grid, checked above).
  const double t_last = t.columns[0].back();
  const auto ms_last = static_cast<std::size_t>(std::llround(t_last * 1000.0));
  EXPECT_EQ(ct::count_frames(d / "frames"), (ms_last + 39) / 40)
      << "last row at t = " << t_last << " s\n" << err;
}

TEST(CosimFaults, AVisualizerThatStopsAnsweringTimesOut) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("silent");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe});
  std::vector<std::string> args = kLongIrbRun;
  args.insert(args.end(), {"--visual", pipe, "--visual-timeout", "1", "--out", d / "r.csv"});
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", kMidRunRows, milliseconds(60000))) << run->err();
  serve->kill(SIGSTOP);  // alive, holding its pipes, but silent
  const int code = run->exit_code(milliseconds(30000));
  serve->kill(SIGCONT);
  const std::string err = run->err();
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("within 1.0 s while waiting for the PROBE of STATE seq "), std::string::npos) << err;
  EXPECT_NE(err.find("the peer is alive but not answering"), std::string::npos) << err;
  check_rows(bondsim::plot::read_csv(d / "r.csv"), 0);
}

TEST(CosimFaults, NoVisualizerThereConnectFailsAndTheOldResultsStay) {
  ct::TempDir d;
  { std::ofstream(d / "r.csv") << "old results\n"; }
  auto pipe = ct::start_bondsim(d, "pipe", {"run", kIrbModel, "--visual", ct::unique_pipe("nobody"),
                                            "--visual-timeout", "0.3", "--out", d / "r.csv"});
  EXPECT_EQ(pipe->exit_code(), 1);
  EXPECT_NE(pipe->err().find("error: no server on pipe 'cosimtest-nobody-"), std::string::npos) << pipe->err();
  EXPECT_NE(pipe->err().find("expected a visualizer serving it (bondsim-visual serve SCRIPT --pipe"), std::string::npos);
  auto tcp = ct::start_bondsim(d, "tcp", {"run", kIrbModel, "--visual", "127.0.0.1:1", "--visual-timeout", "0.3",
                                          "--out", d / "r.csv"});
  EXPECT_EQ(tcp->exit_code(), 1);
  EXPECT_NE(tcp->err().find("error: cannot connect to 127.0.0.1:1"), std::string::npos) << tcp->err();
  EXPECT_EQ(ct::slurp(d / "r.csv"), "old results\n");
}

TEST(CosimFaults, HandshakeMismatchIsAnErrorOnBothSides) {
  ct::TempDir d;
  // The robot's six joint angles offered to the pendulum's one-joint scene.
  auto run = ct::start_bondsim(d, "run", {"run", kIrbModel, "--with-visual",
                                          ct::project_path("scripts/impact_pendulum_v1.scn"), "--out", d / "r.csv"});
  EXPECT_EQ(run->exit_code(), 1);
  const std::string err = run->err();
  const std::string why = "the client sends 6 signals (q1_rad, q2_rad, q3_rad, q4_rad, q5_rad, q6_rad), expected 1";
  EXPECT_NE(err.find("bondsim: error: the server on pipe"), std::string::npos) << err;
  EXPECT_NE(err.find("rejected the handshake: " + why), std::string::npos) << err;
  EXPECT_NE(err.find("bondsim-visual serve: rejected the client"), std::string::npos) << err;  // its own stderr
  // A refused handshake is not the visualizer's session: it waits on, and bondsim, its
  // only client, stops it (BYE-less: no session) and says how it ended.
  EXPECT_NE(err.find("bondsim-visual serve: SIGTERM: stopping"), std::string::npos) << err;
  EXPECT_NE(err.find("bondsim-visual (pid "), std::string::npos) << err;
  EXPECT_NE(err.find("exited with status 1"), std::string::npos) << err;
}

TEST(CosimFaults, UsageErrors) {
  ct::TempDir d;
  auto no_block = ct::start_bondsim(d, "noblock", {"run", ct::project_path("tests/cosim/models/no_ipc.bgm"),
                                                   "--visual", "x", "--out", d / "r.csv"});
  EXPECT_EQ(no_block->exit_code(), 1);
  EXPECT_NE(no_block->err().find("no_ipc.bgm: error: found no ipc block in model no_ipc, expected one for --visual"),
            std::string::npos)
      << no_block->err();
  auto missing = ct::start_bondsim(d, "missing", {"run", kIrbModel, "--with-visual", kIrbScript, "--out", d / "r.csv"},
                                   {"BONDSIM_VISUAL=/nonexistent/bondsim-visual"});
  EXPECT_EQ(missing->exit_code(), 1);
  EXPECT_NE(missing->err().find("$BONDSIM_VISUAL is '/nonexistent/bondsim-visual', expected an executable"),
            std::string::npos)
      << missing->err();
  auto bad_script = ct::start_bondsim(d, "badscript", {"run", kIrbModel, "--with-visual", d / "none.scn", "--out", d / "r.csv"});
  EXPECT_EQ(bad_script->exit_code(), 1);
  EXPECT_NE(bad_script->err().find("the visualizer exited before it served pipe"), std::string::npos)
      << bad_script->err();
  auto no_endpoint = std::make_unique<ct::Process>(
      std::vector<std::string>{ct::visual_exe(), "serve", kIrbScript}, d / "ne.out", d / "ne.err");
  EXPECT_EQ(no_endpoint->exit_code(), 1);
  EXPECT_NE(no_endpoint->err().find("no endpoint, expected --pipe NAME or --listen [HOST:]PORT"), std::string::npos);
}
