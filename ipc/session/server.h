#pragma once
// The visualizer's side of a co-simulation session.  A listener thread accepts a client
// (pipe pair or TCP), checks its HELLO against the offer (joint units, probe names,
// token), answers WELCOME or REJECT, then answers every STATE with the PROBE the
// handler computes (same sequence number and time), until BYE, end of stream (the
// client died: reported, never a crash), a protocol error, or stop().  With `persist`
// it then waits for the next client.  A client whose handshake fails (wrong token,
// mismatch, garbage, no HELLO in time) is refused and is not a session: the server
// waits on for its client, persistent or not, so a stray peer cannot end it.
//
//   auto server = Server::on_pipe("robot", options);   // or Server::on_tcp("5000", ...)
//   server->start([&](const State& s) { return scene.probe(s); });
//   SessionSummary end = server->wait();               // non-zero exit unless end.ok()

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "ipc/protocol/handshake.h"
#include "ipc/protocol/messages.h"

namespace bondsim::ipc {

struct SessionSummary;

struct ServerOptions {
  ServerOffer offer;  // TCP: an empty token is taken from $BONDSIM_TOKEN
  bool persist = false;
  // From a client's connection to its HELLO, and for sending a reply.
  std::chrono::milliseconds handshake_timeout{5000};
  // Longest wait for the next STATE; 0 = no limit (a dead client is noticed anyway).
  std::chrono::milliseconds idle_timeout{0};
  std::string fifo_dir;           // "" = default_fifo_dir()
  bool cleanup_on_signal = true;  // remove the FIFOs on SIGINT/SIGTERM/SIGHUP (fifo/signals.h)
  // Connections, rejections, faults; called from the listener thread.  Default: stderr.
  std::function<void(const std::string&)> report;
  // Called on the listener thread when a session has ended (after its report), before
  // the next client is awaited: a persistent server's program finishes its per-session
  // work here (the visualizer's frames).  Called only for sessions (a WELCOME was sent).
  std::function<void(const SessionSummary&)> on_session_end;
  // Called on the listener thread for a client refused in the handshake (after its
  // report), before the server waits on.  Not called for one that left without a byte.
  std::function<void(const SessionSummary&)> on_refused;
};

enum class SessionEnd {
  Bye,            // the client said BYE: the only successful end
  Rejected,       // handshake refused
  PeerLost,       // end of stream / reset: the client died or left without BYE
  ProtocolError,  // malformed or out-of-order frames
  PeerError,      // the client sent ERROR
  HandlerFailed,  // the handler threw or returned the wrong number of points or pairs
  TimedOut,       // no HELLO in time, or idle_timeout passed
  Stopped,        // stop() was called (also when no client ever came)
};
std::string_view end_name(SessionEnd end);

struct SessionSummary {
  SessionEnd end = SessionEnd::Stopped;
  std::uint64_t states = 0;    // STATEs answered
  std::uint64_t last_seq = 0;  // of the last STATE answered
  double last_t = 0.0;
  std::string message;         // one line saying what happened
  bool started = false;        // the client sent at least one byte
  bool welcomed = false;       // the handshake succeeded: this was a session
  bool ok() const { return end == SessionEnd::Bye; }
};

class Server {
 public:
  // Called on the listener thread for every STATE; returns one point per probe of the
  // offer (seq and t of the reply are set from the STATE).  An exception it throws is
  // sent to the client as ERROR and ends the session.
  using Handler = std::function<ProbeReply(const State&)>;
  // A handler for a server that offers contact pairs: also given, for the session, the
  // index in offer.contacts of each pair the client asked for, in HELLO order; it
  // returns reply.contacts with one entry (1 to kMaxContactPoints points) per index.
  using ContactHandler = std::function<ProbeReply(const State&, std::span<const std::size_t> pairs)>;

  // Throws Error(Setup) if the endpoint cannot be created (see fifo_claim.h, tcp_listener.h).
  static std::unique_ptr<Server> on_pipe(const std::string& name, ServerOptions options);
  static std::unique_ptr<Server> on_tcp(const std::string& listen, ServerOptions options);
  ~Server();  // stops, joins, removes the FIFOs
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  void start(Handler handler);
  void start(ContactHandler handler);
  // Until the listener ends: after one session, or after stop() with `persist` (refused
  // handshakes do not count).  Returns
  // the last session's summary; rethrows an error that ended the listener itself.
  SessionSummary wait();
  // wait() for at most `timeout`; nullopt if the listener is still running.
  std::optional<SessionSummary> wait_for(std::chrono::milliseconds timeout);
  void stop();  // thread-safe; a session in progress ends with BYE to the client

  std::string endpoint() const;  // "pipe 'robot' (/run/user/1000/bondsim)" or "TCP 127.0.0.1:40123"
  std::uint16_t port() const;    // the TCP port (useful with port 0); 0 for pipes
  std::string fifo_dir() const;  // the directory of the FIFOs; "" for TCP

  struct Impl;

 private:
  explicit Server(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::ipc
