// `bondsim-visual serve` keeps the protocol's promises as a program (docs/protocol.md 3,
// docs/cosimulation.md "Faults"): SIGINT, SIGTERM and SIGHUP end it with BYE to the
// client and an exit status, never a death by signal; a refused handshake (a wrong
// token) does not end a server started without --persist.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>

#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;
using std::chrono::milliseconds;

namespace {

const std::string kIrbModel = ct::project_path("models/abb_irb1600");
const std::string kIrbScript = ct::project_path("scripts/abb_irb1600_12.scn");

// The FIFO directory serve names in "waiting for a client on pipe 'NAME' (DIR)", a line
// its listener thread prints, possibly after the "ready" line: waited for.
std::string fifo_dir_of(ct::Process& serve) {
  if (!serve.wait_for_output("waiting for a client on pipe '", milliseconds(30000), true)) return "";
  const std::string err = serve.err();
  const auto at = err.find("waiting for a client on pipe '");
  if (at == std::string::npos) return "";
  const auto open = err.find(" (", at);
  return err.substr(open + 2, err.find(')', open) - open - 2);
}

bool pipe_files_left(const std::string& dir, const std::string& name) {
  for (const char* ext : {".c2s", ".s2c", ".lock", ".client", ".c2s.next", ".s2c.next"})
    if (std::filesystem::exists(dir + "/" + name + ext)) return true;
  return false;
}

// Exit status of a process that must exit, not die by a signal.
int exited_with(ct::Process& p) {
  const auto st = p.wait(milliseconds(60000));
  if (!st) {
    ADD_FAILURE() << "still running";
    return -1;
  }
  EXPECT_TRUE(WIFEXITED(*st)) << "wait status " << *st << (WIFSIGNALED(*st) ? " (killed by a signal)" : "");
  return WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
}

}  // namespace

TEST(ServeStop, SigtermMidRunSaysByeAndExitsOne) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("stop");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe});
  const std::string dir = fifo_dir_of(*serve);
  ASSERT_FALSE(dir.empty()) << serve->err();
  auto run = ct::start_bondsim(d, "run", {"run", kIrbModel, "--t-end", "250", "--visual", pipe, "--visual-timeout",
                                          "60", "--out", d / "r.csv"});
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", 100, milliseconds(60000))) << run->err();  // mid-run
  serve->kill(SIGTERM);
  EXPECT_EQ(exited_with(*serve), 1) << serve->err();
  EXPECT_NE(serve->err().find("bondsim-visual serve: SIGTERM: stopping"), std::string::npos) << serve->err();
  EXPECT_NE(serve->err().find("stopped; said BYE to the client on pipe"), std::string::npos) << serve->err();
  EXPECT_NE(serve->err().find("session 1 ended (stopped)"), std::string::npos) << serve->err();
  EXPECT_FALSE(pipe_files_left(dir, pipe));
  // The dynamics hears the BYE (not an end of stream) while it waits for a PROBE.
  EXPECT_EQ(run->exit_code(), 1);
  EXPECT_NE(run->err().find("ended the session (BYE)"), std::string::npos) << run->err();
}

TEST(ServeStop, SighupToAnIdlePersistentServerAfterAGoodSessionExitsZero) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("hup");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe, "--persist"});
  const std::string dir = fifo_dir_of(*serve);
  auto run = ct::start_bondsim(d, "run", {"run", kIrbModel, "--t-end", "0.05", "--visual", pipe, "--out", d / "r.csv"});
  EXPECT_EQ(run->exit_code(), 0) << run->err();
  ASSERT_TRUE(serve->wait_for_output("waiting for the next client", milliseconds(30000), true)) << serve->err();
  serve->kill(SIGHUP);
  EXPECT_EQ(exited_with(*serve), 0) << serve->err();
  EXPECT_NE(serve->err().find("SIGHUP: stopping"), std::string::npos) << serve->err();
  EXPECT_FALSE(pipe_files_left(dir, pipe));
}

TEST(ServeStop, SigintBeforeAnyClientExitsOne) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("int");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe});
  const std::string dir = fifo_dir_of(*serve);
  serve->kill(SIGINT);
  EXPECT_EQ(exited_with(*serve), 1) << serve->err();
  EXPECT_NE(serve->err().find("stopped before any client connected to pipe"), std::string::npos) << serve->err();
  EXPECT_FALSE(pipe_files_left(dir, pipe));
}

// What an issue found from a second network namespace, here on loopback: a client with
// a wrong token is refused, and the server (no --persist) still serves its own client.
TEST(ServeStop, AWrongTokenDoesNotEndAServerWithoutPersist) {
  ct::TempDir d;
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--listen", "0", "--token", "s3cret"});
  const std::string out = serve->out();
  const auto at = out.find("ready tcp ");
  ASSERT_NE(at, std::string::npos) << out;
  const std::string where = "127.0.0.1:" + std::to_string(std::stoi(out.substr(at + 10)));
  auto stray = ct::start_bondsim(d, "stray", {"run", kIrbModel, "--t-end", "0.01", "--visual", where, "--out",
                                              d / "stray.csv"},
                                 {"BONDSIM_TOKEN=guess"});
  EXPECT_EQ(stray->exit_code(), 1);
  EXPECT_NE(stray->err().find("the token does not match"), std::string::npos) << stray->err();
  auto run = ct::start_bondsim(d, "run", {"run", kIrbModel, "--t-end", "0.05", "--visual", where, "--out", d / "r.csv"},
                               {"BONDSIM_TOKEN=s3cret"});
  EXPECT_EQ(run->exit_code(), 0) << run->err() << serve->err();
  EXPECT_EQ(exited_with(*serve), 0) << serve->err();
  EXPECT_NE(serve->err().find("rejected the client"), std::string::npos) << serve->err();
  EXPECT_NE(serve->err().find("session 1 ended (bye)"), std::string::npos) << serve->err();
}

// docs/protocol.md 3.1: a REJECT names the server by its WELCOME software string (the
// example there is this one), and the refused client does not end the server.
TEST(ServeStop, ARejectionNamesTheServerByItsSoftwareString) {
  ct::TempDir d;
  const std::string pipe = ct::unique_pipe("reject");
  auto serve = ct::start_serve(d, "serve", {kIrbScript, "--pipe", pipe});
  bondsim::ipc::ClientOptions o;
  for (int i = 1; i <= 6; ++i) o.signals.push_back({"q" + std::to_string(i) + "_rad", "rad"});
  o.signals[1] = {"q2_deg", "deg"};
  try {
    bondsim::ipc::Client::connect(bondsim::ipc::parse_endpoint(pipe), o);
    ADD_FAILURE() << "accepted a joint in deg";
  } catch (const bondsim::ipc::Error& e) {
    EXPECT_EQ(e.kind(), bondsim::ipc::Error::Kind::Rejected);
    EXPECT_NE(std::string(e.what()).find("signal 2 'q2_deg' is in 'deg', expected 'rad' (joint 2 of "
                                         "'bondsim-visual (abb_irb1600_12.scn, ABB_IRB1600_12)')"),
              std::string::npos)
        << e.what();
  }
  o.signals[1] = {"q2_rad", "rad"};
  {
    bondsim::ipc::Client c = bondsim::ipc::Client::connect(bondsim::ipc::parse_endpoint(pipe), o);
    c.exchange(1, 0.0, std::vector<double>(6, 0.0));
    c.bye();
  }
  EXPECT_EQ(exited_with(*serve), 0) << serve->err();
}
