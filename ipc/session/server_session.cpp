#include "ipc/session/server_session.h"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"
#include "ipc/protocol/handshake.h"
#include "ipc/transport/connection.h"

namespace bondsim::ipc {

namespace {

std::string at_text(std::uint64_t seq, double t) {
  char b[64];
  std::snprintf(b, sizeof b, "seq %llu, t = %.9g s", static_cast<unsigned long long>(seq), t);
  return b;
}

// A goodbye or complaint to a peer that may already be gone: never throws.
void try_send(Connection& c, const Message& m) {
  try {
    c.send(m, deadline_after(std::chrono::milliseconds(1000)));
  } catch (const Error&) {
  }
}

class Session {
 public:
  Session(Connection& c, const ServerOptions& o, const Server::ContactHandler& h,
          const std::function<void(const std::string&)>& report)
      : c_(c), o_(o), handler_(h), report_(report) {}

  SessionSummary run() {
    const bool ok = handshake();
    s_.started = c_.received_anything();
    if (!ok) return s_;
    while (true) {
      std::optional<Message> other;
      try {
        other = c_.receive_into(state_, deadline_after(o_.idle_timeout));
      } catch (const Error& e) {
        if (e.kind() == Error::Kind::Timeout) {
          // Told to stop by its idle timeout: a client that is merely slow learns why.
          try_send(c_, Bye{s_.last_seq});
          return end(SessionEnd::TimedOut, "nothing from " + c_.peer() + " while waiting for the next STATE for " +
                                               seconds_text(o_.idle_timeout) + " (idle timeout); said BYE");
        }
        return fail_on(e, "while waiting for the next STATE");
      }
      if (!other) {
        if (!answer(state_)) return s_;
        continue;
      }
      const Message& m = *other;
      if (auto* bye = std::get_if<Bye>(&m)) {
        if (bye->seq != s_.last_seq) {
          return protocol_error("BYE seq " + std::to_string(bye->seq) + " after STATE seq " +
                                    std::to_string(s_.last_seq),
                                "the seq of the last STATE sent (" + std::to_string(s_.last_seq) + ")");
        }
        try_send(c_, Bye{s_.last_seq});
        return end(SessionEnd::Bye, c_.peer() + " said BYE after " + std::to_string(s_.states) + " STATEs");
      } else if (auto* e = std::get_if<ErrorReport>(&m)) {
        return end(SessionEnd::PeerError, c_.peer() + " reported an error: " + e->text);
      } else {
        return protocol_error("an unexpected " + std::string(type_name(type_of(m))) + " during the session",
                              "STATE or BYE");
      }
    }
  }

 private:
  bool handshake() {
    Message m;
    try {
      m = c_.receive(deadline_after(o_.handshake_timeout));
    } catch (const Error& e) {
      if (e.kind() == Error::Kind::Malformed) {
        // Also a client of another protocol version lands here: tell it why in REJECT.
        try_send(c_, Reject{e.what()});
        end(SessionEnd::ProtocolError, std::string("rejected a client: ") + e.what());
        return false;
      }
      if (e.kind() == Error::Kind::Timeout) {
        end(SessionEnd::TimedOut,
            "no HELLO from " + c_.peer() + " within " + seconds_text(o_.handshake_timeout) + ", expected one");
        return false;
      }
      if (!c_.received_anything() && e.kind() == Error::Kind::PeerLost) {
        end(SessionEnd::PeerLost, c_.peer() + " left before its HELLO, without a byte");
        return false;
      }
      fail_on(e, "before its HELLO");
      return false;
    }
    auto* hello = std::get_if<Hello>(&m);
    if (hello == nullptr) {
      const std::string why = "the first message is " + std::string(type_name(type_of(m))) + ", expected HELLO";
      try_send(c_, Reject{why});
      end(SessionEnd::ProtocolError, "rejected " + c_.peer() + ": " + why);
      return false;
    }
    if (o_.offer.token.empty() && !hello->token.empty()) {
      report_("note: " + c_.peer() + software(*hello) + " sent a token, but this server requires none; accepted");
    }
    if (auto why = check_hello(*hello, o_.offer)) {
      try_send(c_, Reject{*why});
      end(SessionEnd::Rejected, "rejected " + c_.peer() + software(*hello) + ": " + *why);
      return false;
    }
    signals_ = hello->signals.size();
    pairs_ = requested_pairs(*hello, o_.offer);
    try {
      c_.send(welcome_for(o_.offer, *hello), deadline_after(o_.handshake_timeout));
    } catch (const Error& e) {
      fail_on(e, "while sending WELCOME");
      return false;
    }
    s_.welcomed = true;
    report_("serving " + c_.peer() + software(*hello) + ": " + std::to_string(signals_) + " signals in, " +
            std::to_string(o_.offer.probes.size()) + " probes out" +
            (pairs_.empty() ? std::string() : ", " + std::to_string(pairs_.size()) + " contact pairs"));
    return true;
  }

  bool answer(const State& st) {
    if (st.seq <= s_.last_seq) {
      protocol_error("STATE " + at_text(st.seq, st.t) + " after seq " + std::to_string(s_.last_seq),
                     "increasing sequence numbers", st.seq);
      return false;
    }
    if (st.values.size() != signals_) {
      protocol_error("STATE " + at_text(st.seq, st.t) + " with " + std::to_string(st.values.size()) + " values",
                     std::to_string(signals_) + " as announced in HELLO", st.seq);
      return false;
    }
    ProbeReply reply;
    try {
      reply = handler_(st, pairs_);
    } catch (const std::exception& e) {
      const std::string text = "the visualizer failed on STATE " + at_text(st.seq, st.t) + ": " + e.what();
      try_send(c_, ErrorReport{st.seq, text});
      end(SessionEnd::HandlerFailed, text);
      return false;
    }
    if (reply.points.size() != o_.offer.probes.size()) {
      const std::string text = "the visualizer computed " + std::to_string(reply.points.size()) +
                               " probe points for STATE " + at_text(st.seq, st.t) + ", expected " +
                               std::to_string(o_.offer.probes.size()) + " (one per probe)";
      try_send(c_, ErrorReport{st.seq, text});
      end(SessionEnd::HandlerFailed, text);
      return false;
    }
    if (auto why = contacts_mismatch(reply.contacts)) {
      const std::string text =
          "the visualizer computed " + *why + " for STATE " + at_text(st.seq, st.t) + ", expected " +
          std::to_string(pairs_.size()) + " contact pairs (those of HELLO) of 1 to " +
          std::to_string(kMaxContactPoints) + " points each";
      try_send(c_, ErrorReport{st.seq, text});
      end(SessionEnd::HandlerFailed, text);
      return false;
    }
    // The reply carries the STATE's own stamp, whatever the handler put there.
    reply.seq = st.seq;
    reply.t = st.t;
    try {
      frame_.clear();
      encode_probe(reply.seq, reply.t, reply.points, reply.contacts, frame_);
      c_.send_bytes(frame_, deadline_after(o_.handshake_timeout));
    } catch (const Error& e) {
      fail_on(e, "while answering STATE " + at_text(st.seq, st.t));
      return false;
    }
    ++s_.states;
    s_.last_seq = st.seq;
    s_.last_t = st.t;
    return true;
  }

  // What is wrong with a handler's contacts, or nullopt.
  std::optional<std::string> contacts_mismatch(const std::vector<PairContacts>& contacts) const {
    if (contacts.size() != pairs_.size()) return std::to_string(contacts.size()) + " contact pairs";
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].empty() || contacts[i].size() > kMaxContactPoints) {
        return std::to_string(contacts[i].size()) + " points for contact pair '" + o_.offer.contacts[pairs_[i]] + "'";
      }
    }
    return std::nullopt;
  }

  // `seq`: the STATE the ERROR concerns, 0 for one about no STATE (docs/protocol.md 2.1).
  SessionSummary protocol_error(const std::string& found, const std::string& expected, std::uint64_t seq = 0) {
    const std::string text = "error: " + found + ", expected " + expected;
    try_send(c_, ErrorReport{seq, text});
    return end(SessionEnd::ProtocolError, "from " + c_.peer() + ": " + text);
  }

  SessionSummary fail_on(const Error& e, const std::string& when) {
    switch (e.kind()) {
      case Error::Kind::Malformed:
        try_send(c_, ErrorReport{0, e.what()});  // a broken frame concerns no STATE
        return end(SessionEnd::ProtocolError, e.what());
      case Error::Kind::Timeout:
        return end(SessionEnd::TimedOut, "nothing from " + c_.peer() + " " + when + " for " +
                                             seconds_text(o_.idle_timeout) + " (idle timeout)");
      case Error::Kind::Stopped:
        try_send(c_, Bye{s_.last_seq});
        return end(SessionEnd::Stopped, "stopped; said BYE to " + c_.peer());
      default:
        return end(SessionEnd::PeerLost, std::string(e.what()) + " " + when + ", after " +
                                             std::to_string(s_.states) + " STATEs" + last_text());
    }
  }

  std::string last_text() const {
    return s_.states ? " (last " + at_text(s_.last_seq, s_.last_t) + ")" : std::string();
  }

  static std::string software(const Hello& h) { return h.software.empty() ? "" : " (" + h.software + ")"; }

  SessionSummary end(SessionEnd how, const std::string& message) {
    s_.end = how;
    s_.message = message;
    return s_;
  }

  Connection& c_;
  const ServerOptions& o_;
  const Server::ContactHandler& handler_;
  const std::function<void(const std::string&)>& report_;
  std::size_t signals_ = 0;
  std::vector<std::size_t> pairs_;   // the session's contact pairs, indices into offer.contacts
  std::vector<std::uint8_t> frame_;  // reused for every PROBE
  State state_;                      // reused for every STATE
  SessionSummary s_;
};

}  // namespace

SessionSummary serve_session(Connection& connection, const ServerOptions& options,
                             const Server::ContactHandler& handler,
                             const std::function<void(const std::string&)>& report) {
  Session session(connection, options, handler, report);
  SessionSummary s = session.run();
  report(s.message);
  return s;
}

}  // namespace bondsim::ipc
