#pragma once
// Internal: a ByteStream over a connected Boost.Asio TCP socket in non-blocking mode;
// waits use readiness.h.  TCP_NODELAY is set by whoever connected or accepted it.

#include <boost/asio/ip/tcp.hpp>
#include <memory>

#include "ipc/transport/byte_stream.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

class TcpStream final : public ByteStream {
 public:
  TcpStream(std::shared_ptr<Reactor> reactor, boost::asio::ip::tcp::socket socket);
  ~TcpStream() override;

  Result write_all(std::span<const std::uint8_t> bytes, Deadline deadline) override;
  Result read_some(std::span<std::uint8_t> into, Deadline deadline) override;
  Result read_available(std::span<std::uint8_t> into) override;

 private:
  std::shared_ptr<Reactor> reactor_;
  boost::asio::ip::tcp::socket socket_;
};

// Sets TCP_NODELAY: each frame is one send(), and must leave at once rather than wait
// for the ACK of the previous one (Nagle), which costs ~40 ms with delayed ACKs.
void set_no_delay(boost::asio::ip::tcp::socket& socket);

// Asio opens sockets without close-on-exec; a child process (the visualizer started by
// `bondsim run --with-visual`) that inherited one would keep a connection alive after
// its owner died, hiding the death from the peer.  Call right after open / accept.
void set_close_on_exec(int fd);

}  // namespace bondsim::ipc
