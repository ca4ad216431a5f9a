// ipc_test_peer: the other process of the two-process IPC tests.
//   ipc_test_peer server (--pipe NAME | --listen SPEC) [--dir D] [--joints N] [--probes A,B]
//                 [--token T] [--persist] [--behaviour B] [--after N]
//   ipc_test_peer client (--pipe NAME | --connect HOST:PORT) [--dir D] [--joints N] [--unit U]
//                 [--count N] [--stream] [--behaviour B] [--token T]
// A server prints "listening PORT" (0 for pipes) once it accepts clients.  A normal client
// prints "running" after its first exchange and "ok N" at the end; any ipc::Error becomes
// "error KIND: MESSAGE" and exit status 1.  Behaviours play a misbehaving peer with raw
// bytes on a real transport (see `raw_server` and `raw_client`).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>

#include "fake_scene.h"
#include "ipc/fifo/fifo_connect.h"
#include "ipc/fifo/fifo_listener.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "ipc/session/server.h"
#include "ipc/tcp/tcp_connect.h"
#include "ipc/tcp/tcp_listener.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace ipc = bondsim::ipc;
using ipc::testing::fake_joints;
using ipc::testing::fake_probes;
using ipc::testing::fake_time;

namespace {

struct Options {
  std::string pipe, listen, connect, dir, token, behaviour = "normal", unit = "rad";
  std::vector<std::string> probes{"Point1"};
  std::size_t joints = 6;
  std::uint64_t count = 10, after = 0;
  bool persist = false, stream = false;
};

void say(const std::string& line) {
  std::cout << line << std::endl;  // flushed: the test reads it while we run
}

[[noreturn]] void sleep_forever() {
  while (true) ::pause();
}

ipc::ServerOffer offer(const Options& o) {
  return {std::vector<std::string>(o.joints, "rad"), o.probes, o.token, "fake visualizer"};
}

// With one (zero) contact point for each of `pairs` contact pairs.
std::vector<std::uint8_t> probe_frame(const ipc::State& s, std::size_t probes, std::size_t pairs = 0) {
  ipc::ProbeReply r = fake_probes(s, probes);
  r.contacts.assign(pairs, ipc::PairContacts{ipc::ContactPoint{}});
  return ipc::encode(r);
}

// A server that follows the protocol for `after` STATEs, then misbehaves.
int raw_server(const Options& o) {
  auto reactor = std::make_shared<ipc::Reactor>();
  std::unique_ptr<ipc::FifoListener> fifo;
  std::unique_ptr<ipc::TcpListener> tcp;
  if (!o.pipe.empty()) {
    fifo = std::make_unique<ipc::FifoListener>(o.pipe, o.dir, true, reactor);
  } else {
    tcp = std::make_unique<ipc::TcpListener>(o.listen, o.token, reactor);
  }
  say("listening " + std::to_string(tcp ? tcp->port() : 0));
  auto c = fifo ? fifo->accept(ipc::kNoDeadline) : tcp->accept(ipc::kNoDeadline);
  const ipc::Message hello = c->receive(ipc::kNoDeadline);  // accepted whatever it says
  const auto* h = std::get_if<ipc::Hello>(&hello);
  const std::size_t pairs = h ? h->contacts.size() : 0;
  ipc::Welcome w = ipc::welcome_for(offer(o), h ? *h : ipc::Hello{});
  if (o.behaviour == "bad-welcome") w.joint_units.assign(o.joints, "mm");
  c->send(w, ipc::kNoDeadline);
  if (o.behaviour == "bad-welcome") {
    const ipc::Message m = c->receive(ipc::deadline_after(std::chrono::milliseconds(5000)));
    if (auto* e = std::get_if<ipc::ErrorReport>(&m)) say("got ERROR: " + e->text);
    return 0;
  }
  for (std::uint64_t n = 0;; ++n) {
    const ipc::Message m = c->receive(ipc::kNoDeadline);
    const auto* s = std::get_if<ipc::State>(&m);
    if (s == nullptr) return 0;
    if (n < o.after) {
      c->send_bytes(probe_frame(*s, o.probes.size(), pairs), ipc::kNoDeadline);
      continue;
    }
    std::vector<std::uint8_t> f = probe_frame(*s, o.probes.size(), pairs);
    const std::string& b = o.behaviour;
    if (b == "silent") {
      say("silent after STATE seq " + std::to_string(s->seq));  // a condition for the test
      sleep_forever();
    } else if (b == "garbage") {
      const std::string junk = "GARBAGE GARBAGE GARBAGE GARBAGE!";
      f.assign(junk.begin(), junk.end());
    } else if (b == "truncate") {
      c->send_bytes(std::span(f).first(f.size() / 2), ipc::kNoDeadline);
      std::_Exit(0);  // dies mid-frame
    } else if (b == "huge-length") {
      f[8] = 0xF0, f[9] = 0xFF, f[10] = 0xFF, f[11] = 0xFF;
      f.resize(ipc::kHeaderSize);
    } else if (b == "bad-magic") {
      f[0] = 'X';
    } else if (b == "bad-version") {
      f[4] = 9;
    } else if (b == "wrong-seq") {
      ipc::ProbeReply r = fake_probes(*s, o.probes.size());
      r.seq += 1;
      f = ipc::encode(r);
    } else if (b == "no-contacts") {
      f = probe_frame(*s, o.probes.size());  // a version-1 PROBE in a session with pairs
    } else if (b == "wrong-time") {
      ipc::ProbeReply r = fake_probes(*s, o.probes.size());
      r.t += 1.0;
      f = ipc::encode(r);
    }
    c->send_bytes(f, ipc::kNoDeadline);
    sleep_forever();  // the client must react to what it got, not to our exit
  }
}

int server(const Options& o) {
  if (o.behaviour != "normal" && o.behaviour != "handler-throws") return raw_server(o);
  ipc::ServerOptions so;
  so.offer = offer(o);
  so.persist = o.persist;
  so.fifo_dir = o.dir;
  so.report = [](const std::string& t) { std::cerr << "report: " << t << std::endl; };
  auto s = o.pipe.empty() ? ipc::Server::on_tcp(o.listen, so) : ipc::Server::on_pipe(o.pipe, so);
  const std::size_t probes = o.probes.size();
  const bool throws = o.behaviour == "handler-throws";
  const std::uint64_t after = o.after;
  s->start([probes, throws, after](const ipc::State& st) {
    if (throws && st.seq > after) throw std::runtime_error("the scene cannot be posed");
    return fake_probes(st, probes);
  });
  say("listening " + std::to_string(s->port()));
  const ipc::SessionSummary sum = s->wait();
  say("summary " + std::string(ipc::end_name(sum.end)) + ": " + sum.message);
  return sum.ok() ? 0 : 1;
}

// A client that sends raw bytes: a bad first frame, or after a proper handshake.
int raw_client(const Options& o) {
  auto reactor = std::make_shared<ipc::Reactor>();
  const auto by = ipc::deadline_after(std::chrono::milliseconds(5000));
  auto c = o.pipe.empty() ? ipc::tcp_connect(o.connect, by, reactor) : ipc::fifo_connect(o.pipe, o.dir, by, reactor);
  std::vector<ipc::Signal> sig;
  for (std::size_t i = 0; i < o.joints; ++i) sig.push_back({"q" + std::to_string(i + 1), o.unit});
  std::string b = o.behaviour;
  const bool after_handshake = b.rfind("late-", 0) == 0;
  if (after_handshake) {
    b = b.substr(5);
    c->send(ipc::Hello{sig, o.probes, o.token, "raw client"}, by);
    c->receive(by);  // WELCOME
  }
  std::vector<std::uint8_t> f = after_handshake ? ipc::encode(ipc::State{1, 0.001, fake_joints(1, o.joints)})
                                                : ipc::encode(ipc::Hello{sig, o.probes, o.token, "raw client"});
  if (b == "garbage") {
    const std::string junk = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
    f.assign(junk.begin(), junk.end());
  } else if (b == "bad-magic") {
    f[3] = 'X';
  } else if (b == "bad-version") {
    f[4] = 9;
  } else if (b == "huge-length") {
    f[8] = 0xF0, f[9] = 0xFF, f[10] = 0xFF, f[11] = 0xFF;
    f.resize(ipc::kHeaderSize);
  } else if (b == "truncate") {
    c->send_bytes(std::span(f).first(f.size() / 2), by);
    std::_Exit(0);
  } else if (b == "silent") {
    say("connected");
    sleep_forever();
  }
  c->send_bytes(f, by);
  try {
    const ipc::Message m = c->receive(by);
    if (auto* r = std::get_if<ipc::Reject>(&m)) say("got REJECT: " + r->reason);
    if (auto* e = std::get_if<ipc::ErrorReport>(&m)) say("got ERROR: " + e->text);
  } catch (const ipc::Error& e) {
    say(std::string("error ") + std::string(ipc::kind_name(e.kind())) + ": " + e.what());
  }
  return 0;
}

int client(const Options& o) {
  if (o.behaviour != "normal") return raw_client(o);
  ipc::ClientOptions co;
  for (std::size_t i = 0; i < o.joints; ++i) co.signals.push_back({"q" + std::to_string(i + 1) + "_" + o.unit, o.unit});
  co.probes = o.probes;
  co.token = o.token;
  co.fifo_dir = o.dir;
  co.software = "fake dynamics";
  const ipc::Endpoint where = o.pipe.empty() ? ipc::parse_endpoint(o.connect) : ipc::parse_endpoint(o.pipe);
  ipc::Client c = ipc::Client::connect(where, co);
  say("connected");
  std::uint64_t answered = 0;
  for (std::uint64_t seq = 1; o.count == 0 || seq <= o.count; ++seq) {
    const auto q = fake_joints(seq, o.joints);
    if (o.stream) {
      c.send_state(seq, fake_time(seq), q);
      answered += c.poll_replies().size();
    } else {
      const ipc::ProbeReply r = c.exchange(seq, fake_time(seq), q);
      if (r != fake_probes(ipc::State{seq, fake_time(seq), q}, o.probes.size())) {
        say("error wrong reply to seq " + std::to_string(seq));
        return 1;
      }
      ++answered;
    }
    if (seq == 1) say("running");
  }
  answered += c.wait_replies().size();
  c.bye();
  say("ok " + std::to_string(answered));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the other process of the IPC tests"};
  app.require_subcommand(1);
  Options o;
  for (auto* sub : {app.add_subcommand("server"), app.add_subcommand("client")}) {
    sub->add_option("--pipe", o.pipe);
    sub->add_option("--dir", o.dir);
    sub->add_option("--joints", o.joints);
    sub->add_option("--probes", o.probes)->delimiter(',');
    sub->add_option("--token", o.token);
    sub->add_option("--behaviour", o.behaviour);
    sub->add_option("--after", o.after);
  }
  auto* srv = app.get_subcommand("server");
  srv->add_option("--listen", o.listen);
  srv->add_flag("--persist", o.persist);
  auto* cli = app.get_subcommand("client");
  cli->add_option("--connect", o.connect);
  cli->add_option("--unit", o.unit);
  cli->add_option("--count", o.count);
  cli->add_flag("--stream", o.stream);
  CLI11_PARSE(app, argc, argv);
  try {
    return srv->parsed() ? server(o) : client(o);
  } catch (const ipc::Error& e) {
    say(std::string("error ") + std::string(ipc::kind_name(e.kind())) + ": " + e.what());
    return 1;
  }
}
