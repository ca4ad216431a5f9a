#include "ipc/fifo/fifo_stream.h"

#include <unistd.h>

#include <boost/asio/buffer.hpp>

#include "ipc/transport/readiness.h"

namespace bondsim::ipc {

namespace asio = boost::asio;

FifoStream::FifoStream(std::shared_ptr<Reactor> reactor, int read_fd, int write_fd, int lock_fd)
    : reactor_(std::move(reactor)), in_(reactor_->io(), read_fd), out_(reactor_->io()), lock_fd_(lock_fd) {
  in_.non_blocking(true);  // every read and write is one non-blocking system call
  if (write_fd >= 0) {
    out_.assign(write_fd);
    out_.non_blocking(true);
  }
}

FifoStream::~FifoStream() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

ByteStream::Result FifoStream::write_all(std::span<const std::uint8_t> bytes, Deadline deadline) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    if (!out_.is_open()) return {Status::Eof, 0, "the peer closed its end of the pipe"};
    boost::system::error_code ec;
    const std::size_t n = out_.write_some(asio::buffer(bytes.data() + done, bytes.size() - done), ec);
    if (!ec) {
      done += n;
      continue;
    }
    if (ec != asio::error::would_block && ec != asio::error::try_again) return result_of(ec, 0, Reactor::Wait::Done);
    pollfd f{out_.native_handle(), POLLOUT, 0};
    const Ready r = wait_ready({&f, 1}, deadline, reactor_->stop_fd());
    if (r == Ready::TimedOut) return {Status::TimedOut, 0, {}};
    if (r == Ready::Stopped) return {Status::Stopped, 0, {}};
    if ((f.revents & POLLOUT) == 0) return {Status::Eof, 0, "the peer closed its end of the pipe"};
  }
  return {Status::Ok, done, {}};
}

ByteStream::Result FifoStream::read_now(std::span<std::uint8_t> into) {
  boost::system::error_code ec;
  const std::size_t n = in_.read_some(asio::buffer(into.data(), into.size()), ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) return {Status::Ok, 0, {}};
  if (!ec && n > 0) seen_data_ = true;
  return result_of(ec, n, Reactor::Wait::Done);
}

ByteStream::Result FifoStream::read_some(std::span<std::uint8_t> into, Deadline deadline) {
  while (true) {
    // Until the peer has written, watch our write end too (events 0: poll reports
    // POLLERR there when its reader is gone); afterwards its death shows on the read end.
    const bool watch_out = !seen_data_ && out_.is_open();
    pollfd fds[2] = {{in_.native_handle(), POLLIN, 0}, {watch_out ? out_.native_handle() : -1, 0, 0}};
    const Ready r = wait_ready(std::span(fds, watch_out ? 2 : 1), deadline, reactor_->stop_fd());
    if (r == Ready::TimedOut) return {Status::TimedOut, 0, {}};
    if (r == Ready::Stopped) return {Status::Stopped, 0, {}};
    if (fds[0].revents != 0) {
      const Result now = read_now(into);
      if (now.status != Status::Ok || now.bytes > 0) return now;
      continue;  // readiness without data: poll again
    }
    if (watch_out && fds[1].revents != 0) {
      // What the peer wrote before it went is still ours to read.
      if (seen_data_) {
        const Result now = read_now(into);
        if (now.status != Status::Ok || now.bytes > 0) return now;
      }
      return {Status::Eof, 0, "the peer closed its end of the pipe"};
    }
  }
}

ByteStream::Result FifoStream::read_available(std::span<std::uint8_t> into) {
  if (!seen_data_) {
    pollfd f{in_.native_handle(), POLLIN, 0};
    if (::poll(&f, 1, 0) <= 0) return {Status::Ok, 0, {}};
  }
  return read_now(into);
}

}  // namespace bondsim::ipc
