// The pipe transport's file-system side: a private directory and FIFO pair, stale pairs
// from crashed servers replaced, anything else at those paths refused (never deleted),
// one server and one client per name, and the FIFOs removed on exit and on SIGTERM.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "fake_scene.h"
#include "ipc/fifo/fifo_dir.h"
#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "ipc/session/server.h"
#include "peer_process.h"

namespace bondsim::ipc::testing {
namespace {

using namespace std::chrono_literals;

bool exists(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0;
}

unsigned mode_of(const std::string& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_mode;
}

class FifoSetup : public ::testing::Test {
 protected:
  ServerOptions options() {
    ServerOptions o;
    o.offer = {std::vector<std::string>(6, "rad"), {"Point1"}, "", "test"};
    o.fifo_dir = dir_;
    o.report = [this](const std::string& t) { reports_.push_back(t); };
    return o;
  }
  ClientOptions client_options() {
    ClientOptions o;
    for (int i = 1; i <= 6; ++i) o.signals.push_back({"q" + std::to_string(i) + "_rad", "rad"});
    o.fifo_dir = dir_;
    o.connect_timeout = 2000ms;
    return o;
  }
  std::string setup_error(const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Setup) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }
  void make_dir() { ASSERT_EQ(::mkdir(dir_.c_str(), 0700), 0); }

  TempDir tmp_;
  std::string dir_ = tmp_.path() + "/pipes";  // not there yet: the server creates it
  std::string name_ = unique_name("arm");
  FifoPaths paths_ = fifo_paths(name_, dir_);
  std::vector<std::string> reports_;
};

TEST_F(FifoSetup, PrivateDirectoryAndFifosRemovedOnExit) {
  const mode_t old_umask = ::umask(0);  // the modes must not depend on the umask
  {
    auto server = Server::on_pipe(name_, options());
    ::umask(old_umask);
    EXPECT_EQ(mode_of(dir_) & 07777u, 0700u);
    for (const auto* p : {&paths_.c2s, &paths_.s2c}) {
      EXPECT_TRUE(S_ISFIFO(mode_of(*p))) << *p;
      EXPECT_EQ(mode_of(*p) & 07777u, 0600u) << *p;
    }
    std::ifstream lock(paths_.lock);
    long pid = 0;
    lock >> pid;
    EXPECT_EQ(pid, ::getpid()) << "the lock file names the serving process";
    EXPECT_EQ(server->fifo_dir(), dir_);
  }
  ::umask(old_umask);
  EXPECT_FALSE(exists(paths_.c2s));
  EXPECT_FALSE(exists(paths_.s2c));
  EXPECT_FALSE(exists(paths_.lock));
}

TEST_F(FifoSetup, StalePairFromAKilledServerIsReplaced) {
  PeerProcess crashed({"server", "--pipe", name_, "--dir", dir_});
  ASSERT_TRUE(crashed.expect_line("listening").has_value()) << crashed.stderr_text();
  crashed.kill(SIGKILL);
  ASSERT_TRUE(crashed.wait(5s).has_value());
  ASSERT_TRUE(exists(paths_.c2s)) << "SIGKILL leaves the FIFOs behind";

  auto server = Server::on_pipe(name_, options());
  ASSERT_EQ(reports_.size(), 1u);
  EXPECT_EQ(reports_[0], "replaced the stale pipe pair " + dir_ + "/" + name_ + ".{c2s,s2c} left by process " +
                             std::to_string(crashed.pid()) + ", which is no longer running");
  server->start([](const State& s) { return fake_probes(s, 1); });
  ClientOptions co = client_options();
  co.probes = {"Point1"};
  Client c = Client::connect(parse_endpoint(name_), co);
  EXPECT_EQ(c.exchange(1, 0.0, fake_joints(1, 6)), fake_probes(State{1, 0.0, fake_joints(1, 6)}, 1));
}

TEST_F(FifoSetup, StalePairWithoutALockFile) {
  make_dir();
  ASSERT_EQ(::mkfifo(paths_.c2s.c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(paths_.s2c.c_str(), 0600), 0);
  auto server = Server::on_pipe(name_, options());
  ASSERT_EQ(reports_.size(), 1u);
  EXPECT_NE(reports_[0].find("left by an earlier run, which is no longer running"), std::string::npos) << reports_[0];
}

TEST_F(FifoSetup, SecondServerOnTheSameNameIsRefused) {
  PeerProcess first({"server", "--pipe", name_, "--dir", dir_});
  ASSERT_TRUE(first.expect_line("listening").has_value()) << first.stderr_text();
  const std::string e = setup_error([&] { Server::on_pipe(name_, options()); });
  EXPECT_NE(e.find("pipe '" + name_ + "' is already served by process " + std::to_string(first.pid())),
            std::string::npos)
      << e;
  EXPECT_TRUE(exists(paths_.c2s)) << "the refusal must not touch the live server's pipes";
}

TEST_F(FifoSetup, RegularFileAtAFifoPathIsRefusedAndKept) {
  make_dir();
  { std::ofstream(paths_.c2s) << "precious"; }
  const std::string e = setup_error([&] { Server::on_pipe(name_, options()); });
  EXPECT_EQ(e, paths_.c2s + " exists and is a regular file, expected a FIFO of ours: refusing to replace it "
                            "(remove it or choose another pipe name)");
  std::ifstream f(paths_.c2s);
  std::string content;
  f >> content;
  EXPECT_EQ(content, "precious");
  EXPECT_FALSE(exists(paths_.s2c)) << "nothing half-created";
  EXPECT_FALSE(exists(paths_.lock));
}

TEST_F(FifoSetup, SymlinkAtAFifoPathIsRefused) {
  make_dir();
  ASSERT_EQ(::mkfifo((dir_ + "/elsewhere").c_str(), 0600), 0);
  ASSERT_EQ(::symlink((dir_ + "/elsewhere").c_str(), paths_.s2c.c_str()), 0);
  EXPECT_NE(setup_error([&] { Server::on_pipe(name_, options()); }).find("is a symbolic link"), std::string::npos);
  EXPECT_TRUE(exists(paths_.s2c));
}

TEST_F(FifoSetup, AnotherUsersFifoIsRefused) {
  make_dir();
  ASSERT_EQ(::mkfifo(paths_.c2s.c_str(), 0600), 0);
  if (::chown(paths_.c2s.c_str(), 65534, 65534) != 0) GTEST_SKIP() << "needs root to give a FIFO away";
  EXPECT_EQ(setup_error([&] { Server::on_pipe(name_, options()); }),
            paths_.c2s + " is a FIFO of user 65534, expected one of user " + std::to_string(::geteuid()) +
                ": refusing to replace another user's pipe");
  EXPECT_TRUE(exists(paths_.c2s));
  // The client refuses it too.
  ASSERT_EQ(::mkfifo(paths_.s2c.c_str(), 0600), 0);
  EXPECT_NE(setup_error([&] { Client::connect(parse_endpoint(name_), client_options()); })
                .find("refusing to use another user's pipe"),
            std::string::npos);
}

TEST_F(FifoSetup, DirectoryThatIsNotPrivateIsRefused) {
  ASSERT_EQ(::mkdir(dir_.c_str(), 0755), 0);
  ASSERT_EQ(::chmod(dir_.c_str(), 0755), 0);
  EXPECT_EQ(setup_error([&] { Server::on_pipe(name_, options()); }),
            dir_ + " has mode 0755, expected 0700 (no access for group or others): refusing to use it");
  ASSERT_EQ(::rmdir(dir_.c_str()), 0);
  ASSERT_EQ(::symlink(tmp_.path().c_str(), dir_.c_str()), 0);
  EXPECT_EQ(setup_error([&] { Server::on_pipe(name_, options()); }),
            dir_ + " is a symbolic link, expected a private directory for the pipes: refusing to use it");
  ASSERT_EQ(::unlink(dir_.c_str()), 0);
  ASSERT_EQ(::mkdir(dir_.c_str(), 0700), 0);
  if (::chown(dir_.c_str(), 65534, 65534) == 0) {
    EXPECT_NE(setup_error([&] { Server::on_pipe(name_, options()); }).find("belongs to user 65534"),
              std::string::npos);
  }
}

TEST_F(FifoSetup, ClientRefusesANonFifo) {
  make_dir();
  { std::ofstream(paths_.c2s) << "x"; }
  ASSERT_EQ(::mkfifo(paths_.s2c.c_str(), 0600), 0);
  EXPECT_EQ(setup_error([&] { Client::connect(parse_endpoint(name_), client_options()); }),
            paths_.c2s + " is a regular file, expected the server's FIFO: refusing to use it");
}

TEST_F(FifoSetup, OneClientAtATime) {
  auto server = Server::on_pipe(name_, options());
  server->start([](const State& s) { return fake_probes(s, 1); });
  Client first = Client::connect(parse_endpoint(name_), client_options());
  const std::string e = setup_error([&] { Client::connect(parse_endpoint(name_), client_options()); });
  EXPECT_EQ(e, "another client (process " + std::to_string(::getpid()) + ") is connected to pipe '" + name_ +
                   "', expected it to be free: one client at a time");
  EXPECT_EQ(first.exchange(1, 0.0, fake_joints(1, 6)).seq, 1u) << "the first client is undisturbed";
}

TEST_F(FifoSetup, SigtermRemovesTheFifos) {
  for (int sig : {SIGTERM, SIGINT}) {
    PeerProcess server({"server", "--pipe", name_, "--dir", dir_});
    ASSERT_TRUE(server.expect_line("listening").has_value()) << server.stderr_text();
    ASSERT_TRUE(exists(paths_.c2s));
    server.kill(sig);
    const auto status = server.wait(5s);
    ASSERT_TRUE(status.has_value());
    EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == sig) << "it still dies of the signal";
    EXPECT_FALSE(exists(paths_.c2s));
    EXPECT_FALSE(exists(paths_.s2c));
    EXPECT_FALSE(exists(paths_.lock));
  }
}

}  // namespace
}  // namespace bondsim::ipc::testing
