#include "ipc/session/client.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <optional>
#include <utility>

#include "ipc/fifo/fifo_connect.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"
#include "ipc/protocol/handshake.h"
#include "ipc/tcp/tcp_connect.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

namespace {

std::string at_text(std::uint64_t seq, double t) {
  char b[64];
  std::snprintf(b, sizeof b, "seq %llu (t = %.9g s)", static_cast<unsigned long long>(seq), t);
  return b;
}

struct Sent {
  std::uint64_t seq;
  double t;
};

}  // namespace

struct Client::Impl {
  ClientOptions options;
  std::shared_ptr<Reactor> reactor = std::make_shared<Reactor>();
  std::unique_ptr<Connection> conn;
  Welcome welcome;
  std::deque<Sent> pending;        // STATEs sent and not yet answered, in order
  std::vector<ProbeReply> ready;   // answered, not yet taken
  std::uint64_t last_seq = 0;
  bool closed = false;             // bye() done
  std::unique_ptr<Error> failure;  // the error that ended the session
  std::vector<std::uint8_t> frame; // reused for every STATE
  ProbeReply scratch;              // PROBEs are decoded here

  // Remembers the error, so later calls repeat it, and throws it.
  [[noreturn]] void fail(Error::Kind kind, const std::string& text) {
    failure = std::make_unique<Error>(kind, text);
    throw *failure;
  }

  void check_usable() const {
    if (failure) throw Error(failure->kind(), std::string("the session already failed: ") + failure->what());
    if (closed) throw Error(Error::Kind::Usage, "the session with " + conn->peer() + " was ended by bye()");
  }

  // A peer that breaks the protocol is told so (best effort) before we give up.
  [[noreturn]] void protocol_violation(const std::string& found, const std::string& expected) {
    const std::string text = "from " + conn->peer() + ": error: " + found + ", expected " + expected;
    try {
      conn->send(ErrorReport{last_seq, text}, deadline_after(std::chrono::milliseconds(1000)));
    } catch (const Error&) {
    }
    fail(Error::Kind::Malformed, text);
  }

  void take(Message&& m) {
    if (auto* p = std::get_if<ProbeReply>(&m)) {
      accept_probe(std::move(*p));
      return;
    }
    if (auto* e = std::get_if<ErrorReport>(&m)) fail(Error::Kind::PeerError, conn->peer() + " reported: " + e->text);
    if (std::holds_alternative<Bye>(m)) {
      fail(Error::Kind::Closed, conn->peer() + " ended the session (BYE) with " + std::to_string(pending.size()) +
                                    " STATEs unanswered");
    }
    protocol_violation("an unexpected " + std::string(type_name(type_of(m))) + " during the session", "PROBE");
  }

  // A PROBE must answer a STATE in flight, with its time stamp and WELCOME's point count.
  void accept_probe(ProbeReply&& p) {
    const auto it = std::find_if(pending.begin(), pending.end(), [&](const Sent& s) { return s.seq == p.seq; });
    if (it == pending.end()) {
      protocol_violation("a PROBE for " + at_text(p.seq, p.t) + ", which awaits no answer",
                         "a PROBE for a STATE in flight");
    }
    // Bit-for-bit: the reply must carry the very time stamp that was sent.
    if (std::memcmp(&it->t, &p.t, sizeof(double)) != 0) {
      protocol_violation("the PROBE for seq " + std::to_string(p.seq) + " stamped t = " + std::to_string(p.t),
                         "the STATE's t = " + std::to_string(it->t));
    }
    if (p.points.size() != welcome.probes.size()) {
      protocol_violation("a PROBE with " + std::to_string(p.points.size()) + " points",
                         std::to_string(welcome.probes.size()) + " (one per probe of the WELCOME)");
    }
    if (p.contacts.size() != welcome.contacts.size()) {
      protocol_violation("a PROBE with " + std::to_string(p.contacts.size()) + " contact pairs",
                         std::to_string(welcome.contacts.size()) + " (one per contact pair of the WELCOME)");
    }
    pending.erase(it);
    ready.push_back(std::move(p));
  }

  // Waits for one message and takes it, while awaiting the PROBE of STATE `seq` at `t`
  // (the text of an error names it; it is only formatted then: formatting a double
  // costs more than a whole exchange on one core).
  void receive_one(std::uint64_t seq, double t) {
    std::optional<Message> other;
    try {
      other = conn->receive_into(scratch, deadline_after(options.reply_timeout));
    } catch (const Error& e) {
      const std::string what = "the PROBE of STATE " + at_text(seq, t);
      if (e.kind() == Error::Kind::Timeout) {
        fail(Error::Kind::Timeout, "no answer from " + conn->peer() + " within " +
                                       seconds_text(options.reply_timeout) + " while waiting for " + what +
                                       ": the peer is alive but not answering");
      }
      if (e.kind() == Error::Kind::PeerLost) {
        fail(Error::Kind::PeerLost, "lost the connection while waiting for " + what + ": " + e.what());
      }
      fail(e.kind(), e.what());
    }
    if (other) {
      take(std::move(*other));
    } else {
      accept_probe(std::move(scratch));
    }
  }

  void send_state(std::uint64_t seq, double t, std::span<const double> values) {
    check_usable();
    if (seq <= last_seq) {
      throw Error(Error::Kind::Usage, "STATE seq " + std::to_string(seq) + " after seq " + std::to_string(last_seq) +
                                          ", expected increasing sequence numbers");
    }
    if (values.size() != options.signals.size()) {
      throw Error(Error::Kind::Usage, "STATE with " + std::to_string(values.size()) + " values, expected " +
                                          std::to_string(options.signals.size()) + " (one per signal)");
    }
    if (!std::isfinite(t)) throw Error(Error::Kind::Usage, "STATE time is not finite");
    while (pending.size() >= std::max<std::size_t>(options.window, 1)) {
      receive_one(pending.front().seq, pending.front().t);
    }
    try {
      frame.clear();
      encode_state(seq, t, values, frame);
      conn->send_bytes(frame, deadline_after(options.reply_timeout));
    } catch (const Error& e) {
      if (e.kind() == Error::Kind::PeerLost) explain_loss();
      fail(e.kind(), "cannot send STATE " + at_text(seq, t) + ": " + e.what());
    }
    last_seq = seq;
    pending.push_back({seq, t});
  }

  // A peer that left may have said why (BYE, ERROR) before it went: if that message is
  // waiting to be read, it is the better explanation, thrown by take().
  void explain_loss() {
    try {
      while (auto m = conn->poll()) take(std::move(*m));
    } catch (const Error&) {
      if (failure) throw;
    }
  }

  std::size_t find_ready(std::uint64_t seq) const {
    for (std::size_t i = 0; i < ready.size(); ++i) {
      if (ready[i].seq == seq) return i;
    }
    return ready.size();
  }
};

Client::Client(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Client::Client(Client&&) noexcept = default;
Client& Client::operator=(Client&&) noexcept = default;

Client::~Client() {
  if (!impl_ || impl_->closed || impl_->failure) return;
  try {
    impl_->conn->send(Bye{impl_->last_seq}, deadline_after(std::chrono::milliseconds(500)));
  } catch (const Error&) {
  }
}

Client Client::connect(const Endpoint& where, ClientOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->options = std::move(options);
  Impl& c = *impl;
  if (where.kind == Endpoint::Kind::Tcp && c.options.token.empty()) {
    if (const char* t = std::getenv("BONDSIM_TOKEN")) c.options.token = t;
  }
  const Deadline connect_by = deadline_after(c.options.connect_timeout);
  c.conn = where.kind == Endpoint::Kind::Pipe ? fifo_connect(where.pipe, c.options.fifo_dir, connect_by, c.reactor)
                                              : tcp_connect(where.host_port, connect_by, c.reactor);
  const Hello hello{c.options.signals, c.options.probes, c.options.token, c.options.software, c.options.contacts};
  c.conn->send(hello, deadline_after(c.options.reply_timeout));
  Message m;
  try {
    m = c.conn->receive(deadline_after(c.options.reply_timeout));
  } catch (const Error& e) {
    if (e.kind() == Error::Kind::Timeout) {
      throw Error(Error::Kind::Timeout, "no WELCOME from " + c.conn->peer() + " within " +
                                            seconds_text(c.options.reply_timeout) + " after HELLO");
    }
    throw Error(e.kind(), std::string("during the handshake: ") + e.what());
  }
  if (auto* r = std::get_if<Reject>(&m)) {
    throw Error(Error::Kind::Rejected, c.conn->peer() + " rejected the handshake: " + r->reason);
  }
  if (auto* e = std::get_if<ErrorReport>(&m)) {
    throw Error(Error::Kind::PeerError, c.conn->peer() + " reported: " + e->text);
  }
  auto* w = std::get_if<Welcome>(&m);
  if (w == nullptr) {
    throw Error(Error::Kind::Malformed, "from " + c.conn->peer() + ": error: " +
                                            std::string(type_name(type_of(m))) +
                                            " in answer to HELLO, expected WELCOME or REJECT");
  }
  if (auto why = check_welcome(*w, hello)) {
    try {
      c.conn->send(ErrorReport{0, "the client refuses the WELCOME: " + *why},
                   deadline_after(std::chrono::milliseconds(1000)));
    } catch (const Error&) {
    }
    throw Error(Error::Kind::Rejected, "the WELCOME of " + c.conn->peer() + " does not fit: " + *why);
  }
  c.welcome = std::move(*w);
  return Client(std::move(impl));
}

const Welcome& Client::welcome() const { return impl_->welcome; }
const std::string& Client::peer() const { return impl_->conn->peer(); }

std::size_t Client::probe_index(const std::string& name) const {
  const auto& p = impl_->welcome.probes;
  const auto it = std::find(p.begin(), p.end(), name);
  if (it == p.end()) throw Error(Error::Kind::Usage, "probe '" + name + "' is not served by " + peer());
  return static_cast<std::size_t>(it - p.begin());
}

std::size_t Client::contact_index(const std::string& name) const {
  const auto& c = impl_->welcome.contacts;
  const auto it = std::find(c.begin(), c.end(), name);
  if (it == c.end()) {
    throw Error(Error::Kind::Usage, "contact pair '" + name + "' was not asked for in the HELLO to " + peer());
  }
  return static_cast<std::size_t>(it - c.begin());
}

ProbeReply Client::exchange(std::uint64_t seq, double t, std::span<const double> values) {
  Impl& c = *impl_;
  c.send_state(seq, t, values);
  while (true) {
    const std::size_t i = c.find_ready(seq);
    if (i < c.ready.size()) {
      ProbeReply r = std::move(c.ready[i]);
      c.ready.erase(c.ready.begin() + static_cast<std::ptrdiff_t>(i));
      return r;
    }
    c.receive_one(seq, t);
  }
}

void Client::send_state(std::uint64_t seq, double t, std::span<const double> values) {
  impl_->send_state(seq, t, values);
}

std::vector<ProbeReply> Client::poll_replies() {
  Impl& c = *impl_;
  if (c.closed && !c.failure) return std::exchange(c.ready, {});  // what bye() collected
  c.check_usable();
  try {
    while (auto m = c.conn->poll()) c.take(std::move(*m));
  } catch (const Error& e) {
    if (!c.failure) c.fail(e.kind(), std::string("while polling for replies: ") + e.what());
    throw;
  }
  return std::exchange(c.ready, {});
}

std::vector<ProbeReply> Client::wait_replies() {
  Impl& c = *impl_;
  c.check_usable();
  while (!c.pending.empty()) c.receive_one(c.pending.front().seq, c.pending.front().t);
  return std::exchange(c.ready, {});
}

std::size_t Client::in_flight() const { return impl_->pending.size(); }

void Client::bye() {
  Impl& c = *impl_;
  if (c.closed || c.failure) return;
  c.closed = true;
  try {
    c.conn->send(Bye{c.last_seq}, deadline_after(c.options.reply_timeout));
  } catch (const Error& e) {
    c.fail(e.kind(), std::string("cannot say BYE: ") + e.what());
  }
  // Replies still in flight arrive before the server's BYE, which confirms the end.
  while (true) {
    Message m;
    try {
      m = c.conn->receive(deadline_after(c.options.reply_timeout));
    } catch (const Error& e) {
      if (e.kind() == Error::Kind::PeerLost && c.pending.empty()) return;  // closed without BYE: nothing lost
      c.fail(e.kind(), std::string("after BYE: ") + e.what());
    }
    if (std::holds_alternative<Bye>(m)) return;
    c.take(std::move(m));
  }
}

}  // namespace bondsim::ipc
