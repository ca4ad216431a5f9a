#pragma once
// Internal: a ByteStream over a pair of FIFO ends (one read end, one write end) held as
// Boost.Asio posix::stream_descriptors in non-blocking mode; waits use readiness.h.
// Two FIFO facts shape it:
// - read() on a FIFO whose writer has never opened it returns 0, indistinguishable from
//   end of stream, while poll() stays quiet until a writer has written or come and gone;
//   so nothing is read before poll() has said so (or data has been seen);
// - the write end reports POLLERR as soon as the reader is gone, so polling it too
//   notices a peer that died before it ever wrote to us.

#include <boost/asio/posix/stream_descriptor.hpp>
#include <memory>

#include "ipc/transport/byte_stream.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

class FifoStream final : public ByteStream {
 public:
  // Takes ownership of the descriptors; `lock_fd` (or -1) is closed with the stream.
  // `write_fd` -1: the peer already left; what it wrote can still be read.
  FifoStream(std::shared_ptr<Reactor> reactor, int read_fd, int write_fd, int lock_fd = -1);
  ~FifoStream() override;
  FifoStream(const FifoStream&) = delete;
  FifoStream& operator=(const FifoStream&) = delete;

  Result write_all(std::span<const std::uint8_t> bytes, Deadline deadline) override;
  Result read_some(std::span<std::uint8_t> into, Deadline deadline) override;
  Result read_available(std::span<std::uint8_t> into) override;

 private:
  Result read_now(std::span<std::uint8_t> into);

  std::shared_ptr<Reactor> reactor_;
  boost::asio::posix::stream_descriptor in_;
  boost::asio::posix::stream_descriptor out_;
  int lock_fd_;
  bool seen_data_ = false;
};

}  // namespace bondsim::ipc
