#include "ipc/tcp/tcp_stream.h"

#include <fcntl.h>

#include <boost/asio/buffer.hpp>
#include <boost/asio/write.hpp>

namespace bondsim::ipc {

namespace asio = boost::asio;

void set_no_delay(asio::ip::tcp::socket& socket) {
  socket.set_option(asio::ip::tcp::no_delay(true));
}

void set_close_on_exec(int fd) {
  const int flags = ::fcntl(fd, F_GETFD);
  if (flags >= 0) ::fcntl(fd, F_SETFD, flags | FD_CLOEXEC);
}

TcpStream::TcpStream(std::shared_ptr<Reactor> reactor, asio::ip::tcp::socket socket)
    : reactor_(std::move(reactor)), socket_(std::move(socket)) {
  socket_.non_blocking(true);  // read_available() must never block
}

TcpStream::~TcpStream() {
  boost::system::error_code ignored;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

ByteStream::Result TcpStream::write_all(std::span<const std::uint8_t> bytes, Deadline deadline) {
  return run_op(
      *reactor_,
      [&](auto handler) { asio::async_write(socket_, asio::buffer(bytes.data(), bytes.size()), handler); },
      [&] {
        boost::system::error_code ignored;
        socket_.cancel(ignored);
      },
      deadline);
}

ByteStream::Result TcpStream::read_some(std::span<std::uint8_t> into, Deadline deadline) {
  return run_op(
      *reactor_,
      [&](auto handler) { socket_.async_read_some(asio::buffer(into.data(), into.size()), handler); },
      [&] {
        boost::system::error_code ignored;
        socket_.cancel(ignored);
      },
      deadline);
}

ByteStream::Result TcpStream::read_available(std::span<std::uint8_t> into) {
  boost::system::error_code ec;
  const std::size_t n = socket_.read_some(asio::buffer(into.data(), into.size()), ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) return {Status::Ok, 0, {}};
  return result_of(ec, n, Reactor::Wait::Done);
}

}  // namespace bondsim::ipc
