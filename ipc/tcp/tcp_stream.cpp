#include "ipc/tcp/tcp_stream.h"

#include <fcntl.h>

#include <boost/asio/buffer.hpp>

#include "ipc/transport/readiness.h"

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
  socket_.non_blocking(true);  // every read and write is one non-blocking system call
}

TcpStream::~TcpStream() {
  boost::system::error_code ignored;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
}

ByteStream::Result TcpStream::write_all(std::span<const std::uint8_t> bytes, Deadline deadline) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    boost::system::error_code ec;
    // send() with MSG_NOSIGNAL: a dead peer is EPIPE, not SIGPIPE.
    const std::size_t n = socket_.write_some(asio::buffer(bytes.data() + done, bytes.size() - done), ec);
    if (!ec) {
      done += n;
      continue;
    }
    if (ec != asio::error::would_block && ec != asio::error::try_again) return result_of(ec, 0, Reactor::Wait::Done);
    pollfd f{socket_.native_handle(), POLLOUT, 0};
    const Ready r = wait_ready({&f, 1}, deadline, reactor_->stop_fd());
    if (r == Ready::TimedOut) return {Status::TimedOut, 0, {}};
    if (r == Ready::Stopped) return {Status::Stopped, 0, {}};
  }
  return {Status::Ok, done, {}};
}

ByteStream::Result TcpStream::read_some(std::span<std::uint8_t> into, Deadline deadline) {
  while (true) {
    pollfd f{socket_.native_handle(), POLLIN, 0};
    const Ready r = wait_ready({&f, 1}, deadline, reactor_->stop_fd());
    if (r == Ready::TimedOut) return {Status::TimedOut, 0, {}};
    if (r == Ready::Stopped) return {Status::Stopped, 0, {}};
    const Result now = read_available(into);
    if (now.status != Status::Ok || now.bytes > 0) return now;
  }
}

ByteStream::Result TcpStream::read_available(std::span<std::uint8_t> into) {
  boost::system::error_code ec;
  const std::size_t n = socket_.read_some(asio::buffer(into.data(), into.size()), ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) return {Status::Ok, 0, {}};
  return result_of(ec, n, Reactor::Wait::Done);
}

}  // namespace bondsim::ipc
