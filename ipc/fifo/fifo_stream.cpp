#include "ipc/fifo/fifo_stream.h"

#include <unistd.h>

#include <boost/asio/buffer.hpp>
#include <boost/asio/write.hpp>

namespace bondsim::ipc {

namespace asio = boost::asio;

FifoStream::FifoStream(std::shared_ptr<Reactor> reactor, int read_fd, int write_fd, int lock_fd)
    : reactor_(std::move(reactor)),
      in_(reactor_->io(), read_fd),
      out_(reactor_->io()),
      lock_fd_(lock_fd) {
  in_.non_blocking(true);  // read_available() must never block
  if (write_fd < 0) {      // the reader of our write end was gone before we could open it
    watch_done_ = true;
    peer_closed_ = true;
    return;
  }
  out_.assign(write_fd);
  out_.non_blocking(true);
  out_.async_wait(asio::posix::descriptor_base::wait_error, [this](const boost::system::error_code& ec) {
    watch_done_ = true;
    if (!ec) peer_closed_ = true;
  });
}

FifoStream::~FifoStream() {
  // The watch's handler refers to this object: run it (aborted) before we go, since the
  // reactor may outlive us (a persistent server reuses it for the next client).
  if (out_.is_open()) {
    boost::system::error_code ignored;
    out_.cancel(ignored);
  }
  reactor_->drain([this] { return watch_done_; });
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

ByteStream::Result FifoStream::write_all(std::span<const std::uint8_t> bytes, Deadline deadline) {
  if (!out_.is_open()) return {Status::Eof, 0, "the peer closed its end of the pipe"};
  return run_op(
      *reactor_,
      [&](auto handler) { asio::async_write(out_, asio::buffer(bytes.data(), bytes.size()), handler); },
      [&] {
        boost::system::error_code ignored;
        out_.cancel(ignored);  // ends the watch too: a send timeout ends the session anyway
      },
      deadline);
}

ByteStream::Result FifoStream::read_now(std::span<std::uint8_t> into) {
  boost::system::error_code ec;
  const std::size_t n = in_.read_some(asio::buffer(into.data(), into.size()), ec);
  if (ec == asio::error::would_block || ec == asio::error::try_again) return {Status::Ok, 0, {}};
  if (!ec && n > 0) seen_data_ = true;
  return result_of(ec, n, Reactor::Wait::Done);
}

ByteStream::Result FifoStream::wait_for_first_data(Deadline deadline) {
  bool ready = false;
  boost::system::error_code wait_ec;
  in_.async_wait(asio::posix::descriptor_base::wait_read, [&](const boost::system::error_code& ec) {
    ready = true;
    wait_ec = ec;
  });
  const Reactor::Wait w = reactor_->run_until([&] { return ready || peer_closed_; }, deadline);
  if (!ready) {
    boost::system::error_code ignored;
    in_.cancel(ignored);
    reactor_->drain([&] { return ready; });
  }
  if (ready && !wait_ec) return {Status::Ok, 0, {}};
  if (peer_closed_) return {Status::Ok, 0, {}};  // read what it may have left, then EOF
  return {w == Reactor::Wait::Stopped ? Status::Stopped : Status::TimedOut, 0, {}};
}

ByteStream::Result FifoStream::read_some(std::span<std::uint8_t> into, Deadline deadline) {
  if (!seen_data_) {
    const Result r = wait_for_first_data(deadline);
    if (r.status != Status::Ok) return r;
    Result now = read_now(into);
    if (now.status == Status::Ok && now.bytes == 0) {
      // Readiness without data: the writer came and went, or our reader is gone.
      return {Status::Eof, 0, peer_closed_ ? "the peer closed its end of the pipe" : "end of stream"};
    }
    return now;
  }
  const Result r = run_op(
      *reactor_,
      [&](auto handler) { in_.async_read_some(asio::buffer(into.data(), into.size()), handler); },
      [&] {
        boost::system::error_code ignored;
        in_.cancel(ignored);
      },
      deadline);
  return r;
}

ByteStream::Result FifoStream::read_available(std::span<std::uint8_t> into) {
  if (!seen_data_) return {Status::Ok, 0, {}};
  return read_now(into);
}

}  // namespace bondsim::ipc
