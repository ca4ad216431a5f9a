#pragma once
// The dynamics' side of a co-simulation session.
//
//   Client c = Client::connect(parse_endpoint("robot"), options);   // handshake included
//   ProbeReply r = c.exchange(seq, t, q);    // lock-step: the PROBE of this very STATE
//   ...
//   c.send_state(seq, t, q);                 // streaming: do not wait ...
//   for (auto& r : c.poll_replies()) ...     // ... and take late replies, matched by seq
//   c.bye();
//
// With options.contacts (names of the scene's contact pairs) every reply also carries
// r.contacts[contact_index("Tip")]: that pair's points at the STATE's pose.
//
// Every failure is an ipc::Error with a one-line message naming the peer; after one the
// client is failed and every later call throws it again (a program that continues
// without the visualizer simply stops calling it).  Peer death shows as end of stream
// or a broken pipe, so a waiting call notices it at once; a live peer that does not
// answer gives Error(Timeout) after reply_timeout.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ipc/protocol/messages.h"
#include "ipc/session/endpoint.h"

namespace bondsim::ipc {

struct ClientOptions {
  std::vector<Signal> signals;      // what every STATE carries, one per joint of the server
  std::vector<std::string> probes;  // probes the client needs (the server must have them)
  // Contact pairs whose points every reply carries, in this order (protocol version 2;
  // none: a version-1 session, byte for byte).  The server must declare them all.
  std::vector<std::string> contacts{};
  std::string token;                // TCP: empty = $BONDSIM_TOKEN if set
  std::string software = "bondsim";
  std::chrono::milliseconds connect_timeout{5000};  // for the server to appear
  std::chrono::milliseconds reply_timeout{5000};    // for each awaited message
  std::size_t window = 64;  // streaming: STATEs in flight before send_state waits for a reply
  std::string fifo_dir;     // "" = default_fifo_dir()
};

class Client {
 public:
  // Connects and performs the handshake.  Throws Error(ConnectFailed | Rejected | ...).
  static Client connect(const Endpoint& where, ClientOptions options);
  Client(Client&&) noexcept;
  Client& operator=(Client&&) noexcept;
  ~Client();  // says BYE if the session is still up (without waiting for the answer)

  const Welcome& welcome() const;
  // Index of a probe in every reply's points; throws Error(Usage) for an unknown name.
  std::size_t probe_index(const std::string& name) const;
  // Index of a contact pair in every reply's contacts; throws Error(Usage) for a pair
  // the client did not ask for.
  std::size_t contact_index(const std::string& name) const;
  const std::string& peer() const;

  // Lock-step: sends STATE and waits for the PROBE with the same seq (and time).
  // Sequence numbers must increase; values.size() must equal the signal count.
  ProbeReply exchange(std::uint64_t seq, double t, std::span<const double> values);

  // Streaming: sends STATE without waiting (unless `window` STATEs are in flight, then
  // it first waits for the oldest reply).
  void send_state(std::uint64_t seq, double t, std::span<const double> values);
  // Replies that have arrived, in arrival order; never waits.
  std::vector<ProbeReply> poll_replies();
  // Waits for the replies of every STATE in flight.
  std::vector<ProbeReply> wait_replies();
  std::size_t in_flight() const;

  // Ends the session: BYE, then waits for the server's BYE (replies still arriving
  // meanwhile are kept for poll_replies).  A no-op after a failure or a previous bye().
  void bye();

  struct Impl;

 private:
  explicit Client(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::ipc
