// The soak test of `bondsim-visual serve --persist`: one server per transport (named
// pipe, TCP loopback), N client sessions back to back against each.  Every 10th client
// (the 7th, 17th, ...) is a separate process SIGKILLed mid-run (after it has had 5
// replies); between sessions, every 10th time, a garbage client sends an HTTP request
// instead of HELLO.
// Every other session makes 20 lock-step exchanges, each reply checked (seq, time, one
// finite point), and says BYE.
//
// Reported per transport: sessions answered, the server's resident memory (VmRSS) and
// open descriptors after the first 100 sessions and at the end (both sampled while a
// session is connected: the same state), the sessions it says ended with BYE, its exit
// status after SIGTERM (0: the last session ended with BYE), and any FIFO file left in
// its directory.  Fails (exit 1) if a good session failed, the descriptors
// differ, memory grew by more than --rss-slack-kib, serve did not exit 0 or left a file.
// The last session is always a good one (N is at least 110).
//
//   bench/soak/run.sh [--sessions 2000]

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <span>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <string>
#include <vector>

#include "ipc/fifo/fifo_connect.h"
#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "ipc/tcp/tcp_connect.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

extern char** environ;

namespace ipc = bondsim::ipc;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Sample {
  long rss_kib = -1;
  long fds = -1;
};

Sample sample(pid_t pid) {
  Sample s;
  std::ifstream st("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(st, line);)
    if (line.rfind("VmRSS:", 0) == 0) s.rss_kib = std::stol(line.substr(6));
  s.fds = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec); !ec && it != fs::end(it);
       it.increment(ec))
    ++s.fds;
  return s;
}

// `serve` with stdout on a pipe (for its "ready" line) and stderr in a file.
struct Serve {
  pid_t pid = -1;
  int out = -1;
  std::string port;  // TCP
  std::string fifo_dir;
};

Serve start_serve(const std::string& exe, const std::vector<std::string>& args, const std::string& err_file) {
  int p[2];
  if (::pipe(p) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, p[0]);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  Serve s;
  if (::posix_spawn(&s.pid, exe.c_str(), &fa, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + exe);
  posix_spawn_file_actions_destroy(&fa);
  ::close(p[1]);
  s.out = p[0];
  std::string line;
  char c;
  while (::read(s.out, &c, 1) == 1 && c != '\n') line += c;
  if (line.rfind("ready ", 0) != 0) throw std::runtime_error("serve did not get ready (see " + err_file + ")");
  if (line.rfind("ready tcp ", 0) == 0) s.port = line.substr(10);
  return s;
}

ipc::ClientOptions client_options() {
  ipc::ClientOptions o;
  for (int i = 1; i <= 6; ++i) o.signals.push_back({"q" + std::to_string(i) + "_rad", "rad"});
  o.probes = {"Point1"};
  o.software = "soak";
  return o;
}

std::vector<double> joints(std::uint64_t seq) {
  std::vector<double> q(6);
  for (std::size_t i = 0; i < 6; ++i) q[i] = 0.001 * static_cast<double>(seq) + 0.1 * static_cast<double>(i);
  return q;
}

// A whole good session; returns what went wrong, or "".
std::string good_session(const ipc::Endpoint& where, std::uint64_t exchanges, const std::function<void()>& connected) {
  try {
    ipc::Client c = ipc::Client::connect(where, client_options());
    connected();
    for (std::uint64_t seq = 1; seq <= exchanges; ++seq) {
      const double t = 0.001 * static_cast<double>(seq);
      const ipc::ProbeReply r = c.exchange(seq, t, joints(seq));
      if (r.seq != seq || r.t != t || r.points.size() != 1 || !std::isfinite(r.points[0].x))
        return "a wrong reply to seq " + std::to_string(seq);
    }
    c.bye();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

// A client process killed after 5 replies.  True if it got them.
bool killed_session(const ipc::Endpoint& where) {
  int p[2];
  if (::pipe(p) != 0) return false;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(p[0]);
    try {
      ipc::Client c = ipc::Client::connect(where, client_options());
      for (std::uint64_t seq = 1;; ++seq) {
        c.exchange(seq, 0.001 * static_cast<double>(seq), joints(seq));
        if (seq == 5 && ::write(p[1], "x", 1) != 1) std::_Exit(2);
      }
    } catch (...) {
      std::_Exit(3);
    }
  }
  ::close(p[1]);
  char c = 0;
  const bool ran = ::read(p[0], &c, 1) == 1;  // a condition: 5 replies, now mid-run
  ::close(p[0]);
  ::kill(child, SIGKILL);
  int st = 0;
  ::waitpid(child, &st, 0);
  return ran;
}

void garbage_client(const ipc::Endpoint& where) {
  try {
    auto reactor = std::make_shared<ipc::Reactor>();
    const auto by = ipc::deadline_after(std::chrono::seconds(5));
    auto conn = where.kind == ipc::Endpoint::Kind::Tcp ? ipc::tcp_connect(where.host_port, by, reactor)
                                                       : ipc::fifo_connect(where.pipe, "", by, reactor);
    const std::string junk = "GET / HTTP/1.1\r\nHost: soak\r\n\r\n";
    conn->send_bytes(std::span(reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()), by);
    (void)conn->receive(by);  // the REJECT
  } catch (const ipc::Error&) {
  }
}

struct Result {
  std::string transport;
  std::size_t good = 0, good_ok = 0, killed = 0, killed_ran = 0, garbage = 0, byes = 0;
  Sample at_100, at_end;
  int exit_status = -1;
  std::vector<std::string> left;
  double seconds = 0;
  std::vector<std::string> failures;
};

Result soak(const std::string& visual, const std::string& script, bool tcp, std::size_t sessions,
            const std::string& log_dir) {
  Result r;
  r.transport = tcp ? "tcp" : "pipe";
  const std::string name = "soak-" + std::to_string(::getpid());
  std::vector<std::string> args{"serve", script, "--persist"};
  if (tcp) {
    args.insert(args.end(), {"--listen", "0"});
  } else {
    args.insert(args.end(), {"--pipe", name});
  }
  const std::string err_file = log_dir + "/serve-" + r.transport + ".err";
  Serve s = start_serve(visual, args, err_file);
  const ipc::Endpoint where = ipc::parse_endpoint(tcp ? "127.0.0.1:" + s.port : name);
  const auto start = Clock::now();
  for (std::size_t i = 1; i <= sessions; ++i) {
    if (i % 10 == 3) {
      garbage_client(where);
      ++r.garbage;
    }
    if (i % 10 == 7) {
      ++r.killed;
      if (killed_session(where)) ++r.killed_ran;
      continue;
    }
    ++r.good;
    const std::string why = good_session(where, 20, [&] {
      if (i == 101) r.at_100 = sample(s.pid);
      if (i == sessions - (sessions % 10 == 7 ? 1 : 0)) r.at_end = sample(s.pid);
    });
    if (why.empty()) {
      ++r.good_ok;
    } else if (r.failures.size() < 5) {
      r.failures.push_back("session " + std::to_string(i) + ": " + why);
    }
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ::kill(s.pid, SIGTERM);
  int st = 0;
  ::waitpid(s.pid, &st, 0);
  r.exit_status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  ::close(s.out);
  std::ifstream err(err_file);
  const std::string text((std::istreambuf_iterator<char>(err)), {});
  for (auto at = text.find(" ended (bye)"); at != std::string::npos; at = text.find(" ended (bye)", at + 1)) ++r.byes;
  if (!tcp) {
    const auto at = text.find("pipe '" + name + "' (");
    if (at != std::string::npos) {
      const auto open = text.find('(', at);
      s.fifo_dir = text.substr(open + 1, text.find(')', open) - open - 1);
      std::error_code ec;
      for (auto it = fs::directory_iterator(s.fifo_dir, ec); !ec && it != fs::end(it); it.increment(ec))
        if (it->path().filename().string().rfind(name, 0) == 0) r.left.push_back(it->path().string());
    } else {
      r.left.push_back("(cannot find the FIFO directory in " + err_file + ")");
    }
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"soak test of bondsim-visual serve --persist (docs/cosimulation.md, Soak)"};
  std::string visual, script, log_dir = fs::temp_directory_path().string();
  std::size_t sessions = 2000;
  long rss_slack_kib = 1024;
  app.add_option("--visual", visual, "the bondsim-visual executable")->required();
  app.add_option("--script", script, "the scene script served")->required();
  app.add_option("--sessions", sessions, "client sessions per transport (default 2000)")
      ->check(CLI::Range(std::size_t{110}, std::size_t{1000000}));
  app.add_option("--rss-slack-kib", rss_slack_kib, "allowed growth of VmRSS from session 100 to the end (1024)");
  app.add_option("--log-dir", log_dir, "where serve's stderr goes (default: the temp folder)");
  CLI11_PARSE(app, argc, argv);
  ::signal(SIGPIPE, SIG_IGN);
  bool ok = true;
  std::printf("%-5s %6s %8s %6s %6s %7s %11s %11s %7s %7s %4s %4s %7s\n", "", "good", "answered", "byes", "killed",
              "garbage", "rss@100 KiB", "rss@end KiB", "fds@100", "fds@end", "exit", "left", "seconds");
  for (bool tcp : {false, true}) {
    const Result r = soak(visual, script, tcp, sessions, log_dir);
    std::printf("%-5s %6zu %8zu %6zu %6zu %7zu %11ld %11ld %7ld %7ld %4d %4zu %7.1f\n", r.transport.c_str(), r.good,
                r.good_ok, r.byes, r.killed, r.garbage, r.at_100.rss_kib, r.at_end.rss_kib, r.at_100.fds, r.at_end.fds,
                r.exit_status, r.left.size(), r.seconds);
    for (const auto& f : r.failures) std::printf("  failed: %s\n", f.c_str());
    for (const auto& f : r.left) std::printf("  left behind: %s\n", f.c_str());
    if (r.killed_ran != r.killed) std::printf("  %zu killed clients never ran\n", r.killed - r.killed_ran);
    ok = ok && r.good_ok == r.good && r.byes == r.good && r.killed_ran == r.killed && r.at_100.fds == r.at_end.fds &&
         r.at_end.rss_kib - r.at_100.rss_kib <= rss_slack_kib && r.exit_status == 0 && r.left.empty();
  }
  std::printf("%s\n", ok ? "soak: ok" : "soak: FAILED");
  return ok ? 0 : 1;
}
