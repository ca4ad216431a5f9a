#include "ipc/protocol/messages.h"

#include <type_traits>

#include "ipc/protocol/error.h"

namespace bondsim::ipc {

std::string_view type_name(MessageType type) {
  switch (type) {
    case MessageType::Hello: return "HELLO";
    case MessageType::Welcome: return "WELCOME";
    case MessageType::Reject: return "REJECT";
    case MessageType::State: return "STATE";
    case MessageType::Probe: return "PROBE";
    case MessageType::Bye: return "BYE";
    case MessageType::Error: return "ERROR";
  }
  return "UNKNOWN";
}

// The variant's alternatives are declared in MessageType order, starting at 1.
MessageType type_of(const Message& message) {
  return static_cast<MessageType>(message.index() + 1);
}

std::string_view kind_name(Error::Kind kind) {
  switch (kind) {
    case Error::Kind::Malformed: return "malformed frame";
    case Error::Kind::Usage: return "usage";
    case Error::Kind::Setup: return "setup";
    case Error::Kind::ConnectFailed: return "connect failed";
    case Error::Kind::Rejected: return "rejected";
    case Error::Kind::Timeout: return "timeout";
    case Error::Kind::PeerLost: return "peer lost";
    case Error::Kind::PeerError: return "peer error";
    case Error::Kind::Closed: return "closed";
    case Error::Kind::Stopped: return "stopped";
  }
  return "unknown";
}

}  // namespace bondsim::ipc

namespace bondsim::ipc {
// type_of() relies on this order.
static_assert(std::is_same_v<std::variant_alternative_t<0, Message>, Hello>);
static_assert(std::is_same_v<std::variant_alternative_t<3, Message>, State>);
static_assert(std::is_same_v<std::variant_alternative_t<4, Message>, ProbeReply>);
static_assert(std::is_same_v<std::variant_alternative_t<6, Message>, ErrorReport>);
static_assert(std::variant_size_v<Message> == kLastType);
}  // namespace bondsim::ipc
