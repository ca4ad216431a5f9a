// ipc_latency: round-trip latency of a lock-step exchange (6 joint values out, one
// probe's x y z back) through bondsim_ipc, beside the bare read()/write() ping-pong of
// the same sizes on the same transport, in the same run (see bare_pingpong.h).
//
//   ipc_latency [--exchanges 100000] [--rounds 5] [--nagle-exchanges 100]
//               [--placement different|same|both] [--transport fifo|tcp|both]
//
// Four implementations per configuration: "bare" (blocking read()/write(), the
// baseline), "ppoll" (bare plus the ppoll() before each read that any implementation
// with a reply timeout and a stop request needs: the floor), "bondsim" (the library),
// "bondsim+contact" (the library, the reply also carrying one contact pair of 4 points:
// a version-2 PROBE of 384 bytes).
// Each runs `rounds` rounds in rotating order (so slow drift of the machine's load hits
// all alike), each round in fresh processes, after 1000 unmeasured warm-up exchanges.  "different cores": server on CPU 1, client on
// CPU 0; "same core": both on CPU 0.  Progress goes to stderr, the table to stdout.
#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bare_pingpong.h"
#include "ipc/session/client.h"
#include "ipc/session/server.h"
#include "latency_stats.h"

extern char** environ;

namespace ipc = bondsim::ipc;
namespace b = bondsim::ipc::bench;

namespace {

constexpr std::size_t kJoints = 6;
constexpr std::size_t kWarmup = 1000;

void pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  if (::sched_setaffinity(0, sizeof set, &set) != 0) throw std::runtime_error("sched_setaffinity failed");
}

ipc::ProbeReply probes_of(const ipc::State& s) {
  double x = 0.0;
  for (std::size_t i = 0; i < s.values.size(); ++i) x += static_cast<double>(i + 1) * s.values[i];
  return {s.seq, s.t, {{x, s.t * 1000.0, 1.0}}};
}

// One contact pair, a manifold of 4 points (what a box resting on a face gives).
ipc::ProbeReply probes_and_contact_of(const ipc::State& s, std::span<const std::size_t> pairs) {
  ipc::ProbeReply r = probes_of(s);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    ipc::PairContacts pair;
    for (int k = 0; k < 4; ++k)
      pair.push_back({-0.1 * k, {s.values[0], 1.0 * k, 0.0}, {s.values[0], 1.0 * k, -0.1 * k}, {0.0, 0.0, 1.0}});
    r.contacts.push_back(std::move(pair));
  }
  return r;
}

// ---- server roles (run in a child process) ----

int serve(const std::string& kind, const std::string& dir, const std::string& name) {
  if (kind == "bare-fifo" || kind == "ppoll-fifo") {
    b::bare_fifo_server(dir + "/c2s", dir + "/s2c", kind == "bare-fifo" ? b::Wait::Blocking : b::Wait::Ppoll);
    return 0;
  }
  if (kind == "bare-tcp" || kind == "ppoll-tcp") {
    b::bare_tcp_server(true, false, kind == "bare-tcp" ? b::Wait::Blocking : b::Wait::Ppoll);
    return 0;
  }
  if (kind == "nagle-tcp") {
    b::bare_tcp_server(false, true, b::Wait::Blocking);
    return 0;
  }
  ipc::ServerOptions o;
  o.offer = {std::vector<std::string>(kJoints, "rad"), {"Point1"}, "", "ipc_latency", {"Tip"}};
  o.fifo_dir = dir;
  o.report = [](const std::string&) {};
  const bool fifo = kind == "bondsim-fifo" || kind == "bondsim+contact-fifo";
  auto server = fifo ? ipc::Server::on_pipe(name, o) : ipc::Server::on_tcp("0", o);
  server->start(ipc::Server::ContactHandler(probes_and_contact_of));  // no pairs asked: probes_of
  std::printf("ready %u\n", static_cast<unsigned>(server->port()));
  std::fflush(stdout);
  return server->wait().ok() ? 0 : 1;
}

// ---- the driver ----

struct Child {
  pid_t pid = -1;
  std::uint16_t port = 0;
};

Child spawn_server(const std::string& kind, const std::string& dir, const std::string& name, int cpu) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args{self, "--serve", kind, "--dir", dir, "--name", name, "--cpu", std::to_string(cpu)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child c;
  if (::posix_spawn(&c.pid, self.c_str(), &fa, nullptr, argv.data(), environ) != 0) throw std::runtime_error("spawn");
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  FILE* f = ::fdopen(fds[0], "r");
  unsigned port = 0;
  if (std::fscanf(f, "ready %u", &port) != 1) throw std::runtime_error("server " + kind + " did not start");
  std::fclose(f);
  c.port = static_cast<std::uint16_t>(port);
  return c;
}

void reap(const Child& c) {
  int st = 0;
  ::waitpid(c.pid, &st, 0);
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) throw std::runtime_error("a benchmark server failed");
}

std::vector<std::int64_t> bondsim_client(const ipc::Endpoint& where, const std::string& dir, std::size_t n,
                                         bool contact) {
  ipc::ClientOptions o;
  for (std::size_t i = 0; i < kJoints; ++i) o.signals.push_back({"q" + std::to_string(i + 1) + "_rad", "rad"});
  o.probes = {"Point1"};
  if (contact) o.contacts = {"Tip"};
  o.fifo_dir = dir;
  ipc::Client c = ipc::Client::connect(where, o);
  std::vector<std::int64_t> ns;
  ns.reserve(n);
  std::vector<double> q(kJoints, 0.1);
  for (std::uint64_t seq = 1; seq <= kWarmup + n; ++seq) {
    q[0] = static_cast<double>(seq) * 1e-3;
    const auto t0 = std::chrono::steady_clock::now();
    const ipc::ProbeReply r = c.exchange(seq, static_cast<double>(seq) * 1e-3, q);
    const auto t1 = std::chrono::steady_clock::now();
    if (r.seq != seq || r.contacts.size() != o.contacts.size()) throw std::runtime_error("wrong reply");
    if (seq > kWarmup) ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  c.bye();
  return ns;
}

// One round of one implementation on one transport; returns the measured samples.
std::vector<std::int64_t> round(const std::string& impl, const std::string& transport, int server_cpu,
                                const std::string& dir, std::size_t n, int index) {
  const std::string name = "bench" + std::to_string(index);
  const bool bare_like = impl == "bare" || impl == "ppoll";
  const b::Wait wait = impl == "ppoll" ? b::Wait::Ppoll : b::Wait::Blocking;
  if (bare_like && transport == "fifo") {
    ::unlink((dir + "/c2s").c_str());
    ::unlink((dir + "/s2c").c_str());
    ::mkfifo((dir + "/c2s").c_str(), 0600);
    ::mkfifo((dir + "/s2c").c_str(), 0600);
  }
  const std::string kind = impl == "nagle" ? "nagle-tcp" : impl + "-" + transport;
  std::vector<std::int64_t> ns;
  if (bare_like && transport == "fifo") {
    // Its server blocks in open() until we open too and only then says "ready", so our
    // side opens (and runs) on a thread while we wait for that line.
    std::vector<std::int64_t> all;
    std::thread client([&] { all = b::bare_fifo_client(dir + "/c2s", dir + "/s2c", kWarmup + n, wait); });
    const Child c = spawn_server(kind, dir, name, server_cpu);
    client.join();
    reap(c);
    ns.assign(all.begin() + static_cast<std::ptrdiff_t>(kWarmup), all.end());
    return ns;
  }
  const Child c = spawn_server(kind, dir, name, server_cpu);
  if (bare_like || kind == "nagle-tcp") {
    const bool no_delay = kind != "nagle-tcp";
    const std::size_t warm = no_delay ? kWarmup : 2;
    auto all = b::bare_tcp_client(c.port, no_delay, warm + n, wait);
    ns.assign(all.begin() + static_cast<std::ptrdiff_t>(warm), all.end());
  } else {
    const ipc::Endpoint where = ipc::parse_endpoint(transport == "fifo" ? name : "127.0.0.1:" + std::to_string(c.port));
    ns = bondsim_client(where, dir, n, impl == "bondsim+contact");
  }
  reap(c);
  return ns;
}

struct Row {
  std::string transport, placement, impl;
  b::LatencyStats s;
  double ratio = 0;  // bondsim median / bare median
};

void print_table(const std::vector<Row>& rows) {
  std::printf("\n%-22s %-16s %-15s %8s %11s %11s %11s %8s %s\n", "transport", "placement", "impl", "n", "median_us",
              "p99_us", "max_us", "ratio", "target (<= 1.25x bare median)");
  for (const auto& r : rows) {
    std::printf("%-22s %-16s %-15s %8zu %11.1f %11.1f %11.1f", r.transport.c_str(), r.placement.c_str(),
                r.impl.c_str(), r.s.n, r.s.median_us, r.s.p99_us, r.s.max_us);
    if (r.ratio > 0 && r.impl == "ppoll") {
      std::printf(" %8.3f (bare + the waits a timeout needs: the floor)\n", r.ratio);
    } else if (r.ratio > 0) {
      std::printf(" %8.3f %s\n", r.ratio, r.ratio <= 1.25 ? "met" : "MISSED");
    } else {
      std::printf(" %8s\n", "-");
    }
  }
}

int drive(std::size_t n, int rounds, std::size_t nagle_n, const std::string& only_placement,
          const std::string& only_transport) {
  const unsigned cpus = std::thread::hardware_concurrency();
  std::string dir_tmpl = "/tmp/bondsim-ipc-bench-XXXXXX";
  if (::mkdtemp(dir_tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp");
  const std::string dir = dir_tmpl;
  std::vector<Row> rows;
  int index = 0;
  struct Placement {
    std::string name;
    int client_cpu, server_cpu;
  };
  std::vector<Placement> placements;
  if (cpus >= 2 && only_placement != "same") placements.push_back({"different cores", 0, 1});
  if (only_placement != "different") placements.push_back({"same core", 0, 0});
  const std::size_t per_round = (n + static_cast<std::size_t>(rounds) - 1) / static_cast<std::size_t>(rounds);
  for (const auto& p : placements) {
    pin_to(p.client_cpu);  // children start with this mask, then pin themselves
    for (const std::string transport : {"fifo", "tcp"}) {
      if (only_transport != "both" && only_transport != transport) continue;
      std::map<std::string, std::vector<std::int64_t>> samples;
      for (int r = 0; r < rounds; ++r) {
        // Rotate the order each round, so drift of the machine's load hits all alike.
        const std::vector<std::string> order{"bare", "ppoll", "bondsim", "bondsim+contact"};
        for (std::size_t k = 0; k < order.size(); ++k) {
          const std::string& impl = order[(k + static_cast<std::size_t>(r)) % order.size()];
          std::cerr << "ipc_latency: " << p.name << ", " << transport << ", " << impl << ", round " << r + 1 << "/"
                    << rounds << " (" << per_round << " exchanges)\n";
          auto ns = round(impl, transport, p.server_cpu, dir, per_round, index++);
          samples[impl].insert(samples[impl].end(), ns.begin(), ns.end());
        }
      }
      const std::string tname = transport == "fifo" ? "fifo" : "tcp (TCP_NODELAY)";
      Row bare{tname, p.name, "bare", b::summarize(samples["bare"]), 0};
      Row floor{tname, p.name, "ppoll", b::summarize(samples["ppoll"]), 0};
      Row ours{tname, p.name, "bondsim", b::summarize(samples["bondsim"]), 0};
      Row contact{tname, p.name, "bondsim+contact", b::summarize(samples["bondsim+contact"]), 0};
      floor.ratio = floor.s.median_us / bare.s.median_us;
      ours.ratio = ours.s.median_us / bare.s.median_us;
      contact.ratio = contact.s.median_us / bare.s.median_us;
      rows.push_back(bare);
      rows.push_back(floor);
      rows.push_back(ours);
      rows.push_back(contact);
    }
    if (nagle_n > 0 && only_transport != "fifo") {
      std::cerr << "ipc_latency: " << p.name << ", tcp without TCP_NODELAY, reply in two writes (" << nagle_n
                << " exchanges)\n";
      rows.push_back({"tcp, Nagle, 2 writes", p.name, "bare", b::summarize(round("nagle", "tcp", p.server_cpu, dir, nagle_n, index++)), 0});
    }
  }
  std::filesystem::remove_all(dir);
  std::printf("lock-step round trip: 80-byte request (STATE, 6 joints), 56-byte reply (PROBE, 1 probe); "
              "+contact: 384-byte reply (1 probe, 1 pair of 4 contact points)\n");
  print_table(rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"IPC round-trip latency: bondsim_ipc against bare read()/write()"};
  std::size_t n = 100000, nagle_n = 100;
  int rounds = 5, cpu = -1;
  std::string serve_kind, dir, name, placement = "both", transport = "both";
  app.add_option("--exchanges", n, "measured exchanges per configuration and implementation");
  app.add_option("--rounds", rounds, "alternating rounds the exchanges are split into")->check(CLI::PositiveNumber);
  app.add_option("--nagle-exchanges", nagle_n, "exchanges of the TCP-without-NODELAY case (0: skip)");
  app.add_option("--placement", placement, "different, same or both")->check(CLI::IsMember({"different", "same", "both"}));
  app.add_option("--transport", transport, "fifo, tcp or both")->check(CLI::IsMember({"fifo", "tcp", "both"}));
  app.add_option("--serve", serve_kind)->group("");  // internal: the server child
  app.add_option("--dir", dir)->group("");
  app.add_option("--name", name)->group("");
  app.add_option("--cpu", cpu)->group("");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!serve_kind.empty()) {
      if (cpu >= 0) pin_to(cpu);
      return serve(serve_kind, dir, name);
    }
    return drive(n, rounds, nagle_n, placement, transport);
  } catch (const std::exception& e) {
    std::cerr << "ipc_latency: error: " << e.what() << "\n";
    return 1;
  }
}
