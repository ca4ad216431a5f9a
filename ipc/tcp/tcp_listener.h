#pragma once
// Server side of the TCP transport: listens on 127.0.0.1 unless told otherwise, and
// refuses to listen beyond loopback without a token (the handshake then requires it:
// anyone on the LAN could otherwise drive the visualizer).

#include <cstdint>
#include <memory>
#include <string>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Connection;
class Reactor;

class TcpListener {
 public:
  // `listen` is "[HOST:]PORT" (PORT 0: the system picks one, see port()).  Throws
  // Error(Setup) for a bad address, a busy port, or a non-loopback address without token.
  TcpListener(const std::string& listen, const std::string& token, std::shared_ptr<Reactor> reactor);
  ~TcpListener();

  // Throws Error(Stopped | Timeout).
  std::unique_ptr<Connection> accept(Deadline deadline);

  std::uint16_t port() const;
  std::string describe() const;  // "TCP 127.0.0.1:40123"
  bool loopback() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::ipc
