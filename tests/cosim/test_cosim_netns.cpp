// Another host, for real: the visualizer and the dynamics in two network namespaces
// joined by a veth pair (10.77.0.1 <-> 10.77.0.2), made and removed here, over TCP with
// a token (docs/cosimulation.md, TCP).  The full IRB 1600 run, a client with a wrong
// token (refused; the server, not persistent, still serves the real client), and the
// server killed mid-run.  Skipped, with the reason, where namespaces cannot be made
// (not root, no `ip`, a container without CAP_SYS_ADMIN).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "tests/cosim/cosim_support.h"
#include "tests/support/irb1600_dh.h"

namespace ct = bondsim::cosim_test;
namespace bt = bondsim::testing;
using std::chrono::milliseconds;

namespace {

const std::string kIrbModel = ct::project_path("models/abb_irb1600");
const std::string kIrbScript = ct::project_path("scripts/abb_irb1600_12.scn");
const std::string kToken = "veth-s3cret";
// As in test_cosim_end_to_end.cpp: the probe against the DH tip of the same row's
// angles agrees to rounding (4.5e-13 mm measured); the bound is ~4x that.
constexpr double kSameRowMm = 2e-12;

std::string find_ip() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

// Runs `ip ARGS`, quiet; true on success.
bool ip(const std::string& exe, const std::string& args) {
  return std::system((exe + " " + args + " >/dev/null 2>&1").c_str()) == 0;
}

class NetnsPair : public ::testing::Test {
 protected:
  void SetUp() override {
    ip_ = find_ip();
    if (ip_.empty()) GTEST_SKIP() << "no `ip` (iproute2) on this machine: cannot make network namespaces";
    if (::geteuid() != 0) GTEST_SKIP() << "not root: cannot make network namespaces";
    const std::string tag = std::to_string(::getpid());
    vis_ = "bsv" + tag;
    dyn_ = "bsd" + tag;
    if (!ip(ip_, "netns add " + vis_)) GTEST_SKIP() << "`ip netns add` is not allowed here (no CAP_SYS_ADMIN?)";
    made_vis_ = true;
    if (!ip(ip_, "netns add " + dyn_)) GTEST_SKIP() << "`ip netns add` is not allowed a second time";
    made_dyn_ = true;
    const std::string a = "va" + tag, b = "vb" + tag;
    const bool ok = ip(ip_, "link add " + a + " type veth peer name " + b) &&
                    ip(ip_, "link set " + a + " netns " + vis_) && ip(ip_, "link set " + b + " netns " + dyn_) &&
                    ip(ip_, "-n " + vis_ + " addr add 10.77.0.1/24 dev " + a) &&
                    ip(ip_, "-n " + dyn_ + " addr add 10.77.0.2/24 dev " + b) &&
                    ip(ip_, "-n " + vis_ + " link set " + a + " up") &&
                    ip(ip_, "-n " + dyn_ + " link set " + b + " up") &&
                    ip(ip_, "-n " + vis_ + " link set lo up") && ip(ip_, "-n " + dyn_ + " link set lo up");
    if (!ok) GTEST_SKIP() << "cannot make a veth pair between the namespaces here";
  }
  void TearDown() override {
    // Deleting a namespace deletes its end of the veth pair, and so the pair.
    if (made_vis_) ip(ip_, "netns delete " + vis_);
    if (made_dyn_) ip(ip_, "netns delete " + dyn_);
  }

  std::vector<std::string> in(const std::string& ns, std::vector<std::string> args) const {
    args.insert(args.begin(), {ip_, "netns", "exec", ns});
    return args;
  }
  // serve in the visualizer's namespace, listening on its veth address; returns the port.
  std::unique_ptr<ct::Process> serve(const ct::TempDir& d, const std::string& tag, std::string* where) {
    auto p = std::make_unique<ct::Process>(
        in(vis_, {ct::visual_exe(), "serve", kIrbScript, "--listen", "10.77.0.1:0", "--token", kToken}),
        d / (tag + ".out"), d / (tag + ".err"));
    EXPECT_TRUE(p->wait_for_output("ready tcp ", milliseconds(30000))) << p->err();
    const std::string out = p->out();
    const auto at = out.find("ready tcp ");
    *where = at == std::string::npos ? "" : "10.77.0.1:" + std::to_string(std::stoi(out.substr(at + 10)));
    return p;
  }
  std::unique_ptr<ct::Process> dynamics(const ct::TempDir& d, const std::string& tag, const std::string& token,
                                        std::vector<std::string> args) {
    args.insert(args.begin(), ct::bondsim_exe());
    return std::make_unique<ct::Process>(in(dyn_, args), d / (tag + ".out"), d / (tag + ".err"),
                                         std::vector<std::string>{"BONDSIM_TOKEN=" + token});
  }

  std::string ip_, vis_, dyn_;
  bool made_vis_ = false, made_dyn_ = false;
};

TEST_F(NetnsPair, WrongTokenIsRefusedThenTheFullIrbRunIsServed) {
  ct::TempDir d;
  std::string where;
  auto server = serve(d, "serve", &where);
  ASSERT_FALSE(where.empty());
  auto stray = dynamics(d, "stray", "guess", {"run", kIrbModel, "--t-end", "0.01", "--visual", where, "--out",
                                              d / "stray.csv"});
  EXPECT_EQ(stray->exit_code(), 1);
  EXPECT_NE(stray->err().find("rejected the handshake: the token does not match"), std::string::npos) << stray->err();
  EXPECT_FALSE(server->wait(milliseconds(0))) << "a wrong token ended the server: " << server->err();
  auto run = dynamics(d, "run", kToken, {"run", kIrbModel, "--visual", where, "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  EXPECT_EQ(server->exit_code(milliseconds(30000)), 0) << server->err();
  EXPECT_NE(server->err().find("rejected the client 10.77.0.2:"), std::string::npos) << server->err();
  EXPECT_NE(server->err().find("session 1 ended (bye)"), std::string::npos) << server->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 25001u);  // 25 s every 1 ms, each row with its own exchange across the pair
  std::size_t q[6];
  for (int i = 0; i < 6; ++i) q[i] = ct::column(t, "q" + std::to_string(i + 1) + "_rad");
  const std::size_t p[3] = {ct::column(t, "Point1_x_mm"), ct::column(t, "Point1_y_mm"), ct::column(t, "Point1_z_mm")};
  double worst = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    bt::Irb1600Angles th;
    for (int i = 0; i < 6; ++i) th[static_cast<std::size_t>(i)] = t.columns[q[i]][r];
    const Eigen::Vector3d dh = bt::irb1600_tip(th);
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(t.columns[p[a]][r] - dh[a]));
  }
  EXPECT_LT(worst, kSameRowMm);
}

TEST_F(NetnsPair, ServerKilledMidRunIsNoticedFromTheConnection) {
  ct::TempDir d;
  std::string where;
  auto server = serve(d, "serve", &where);
  ASSERT_FALSE(where.empty());
  // The reply timeout far beyond the test's patience: only the connection can tell.
  auto run = dynamics(d, "run", kToken, {"run", kIrbModel, "--t-end", "250", "--visual", where,
                                         "--visual-timeout", "60", "--out", d / "r.csv"});
  ASSERT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", 100, milliseconds(60000))) << run->err();
  server->kill(SIGKILL);  // `ip netns exec` has exec'ed the server: this is its pid
  EXPECT_EQ(run->exit_code(milliseconds(30000)), 1) << run->err();
  const std::string err = run->err();
  EXPECT_NE(err.find("error: lost the visualizer at t = "), std::string::npos) << err;
  EXPECT_EQ(err.find("no answer from"), std::string::npos) << err;
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  EXPECT_FALSE(t.dropped_incomplete_row);
  EXPECT_GE(t.rows(), 100u);
}

}  // namespace
