#pragma once
// A connected, bidirectional byte stream with deadlines: what a transport (fifo/, tcp/)
// provides and Connection frames.  Implementations keep Boost.Asio out of this header.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class ByteStream {
 public:
  enum class Status {
    Ok,        // `bytes` moved (0 only from read_available: nothing there yet)
    Eof,       // the peer closed its end or died
    TimedOut,  // deadline passed
    Stopped,   // Reactor::request_stop() from another thread
    Failed,    // any other I/O error, described in `error`
  };
  struct Result {
    Status status = Status::Ok;
    std::size_t bytes = 0;
    std::string error;  // the system's text for Failed (and for Eof, what ended it)
  };

  virtual ~ByteStream() = default;
  // All of `bytes`, as one write() / send() whenever the kernel takes it (messages are
  // small), so a frame never leaves in pieces that Nagle or a reader could split.
  virtual Result write_all(std::span<const std::uint8_t> bytes, Deadline deadline) = 0;
  // Waits for at least one byte (or end of stream) until the deadline.
  virtual Result read_some(std::span<std::uint8_t> into, Deadline deadline) = 0;
  // Never waits: Ok with 0 bytes when nothing has arrived.
  virtual Result read_available(std::span<std::uint8_t> into) = 0;
};

}  // namespace bondsim::ipc
