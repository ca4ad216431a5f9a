#pragma once
// The one exception type of the IPC library.  Its kind lets a program decide what to do
// (e.g. `--on-visual-loss continue` only for PeerLost and Timeout); what() is the full
// printable text, which always names the peer or stream position it is about.

#include <stdexcept>
#include <string>
#include <string_view>

namespace bondsim::ipc {

class Error : public std::runtime_error {
 public:
  enum class Kind {
    Malformed,      // a frame that breaks docs/protocol.md (decoder)
    Usage,          // a caller passed something the protocol cannot carry (encoder, API)
    Setup,          // cannot create or use an endpoint: bad name, refused path, token missing
    ConnectFailed,  // no server there within the connect timeout
    Rejected,       // handshake refused (by either side), with the reason
    Timeout,        // the peer is alive but did not answer in time
    PeerLost,       // end of stream, broken pipe, connection reset: the peer died or left
    PeerError,      // the peer sent an ERROR message
    Closed,         // the peer said BYE while we still expected an answer
    Stopped,        // our own side asked the wait to stop (Server::stop)
  };

  Error(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

std::string_view kind_name(Error::Kind kind);

}  // namespace bondsim::ipc
