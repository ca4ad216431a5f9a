#include "ipc/transport/connection.h"

#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"

namespace bondsim::ipc {

namespace {
// Large enough for many small frames per read() (streaming mode drains a backlog in one
// call), small enough to stay in cache.
constexpr std::size_t kReadChunk = 64 * 1024;
}  // namespace

Connection::Connection(std::unique_ptr<ByteStream> stream, std::string peer)
    : stream_(std::move(stream)), peer_(std::move(peer)), in_(kReadChunk) {}

Connection::~Connection() = default;

void Connection::send(const Message& message, Deadline deadline) {
  out_.clear();
  encode(message, out_);
  send_bytes(out_, deadline);
}

void Connection::send_bytes(std::span<const std::uint8_t> bytes, Deadline deadline) {
  const ByteStream::Result r = stream_->write_all(bytes, deadline);
  switch (r.status) {
    case ByteStream::Status::Ok: return;
    case ByteStream::Status::Eof:
      throw Error(Error::Kind::PeerLost, peer_ + " closed the connection or died (" + r.error + ")");
    case ByteStream::Status::TimedOut:
      throw Error(Error::Kind::Timeout, peer_ + " does not read what is sent to it");
    case ByteStream::Status::Stopped:
      throw Error(Error::Kind::Stopped, "stopped while sending to " + peer_);
    case ByteStream::Status::Failed:
      throw Error(Error::Kind::PeerLost, "cannot send to " + peer_ + ": " + r.error);
  }
}

std::optional<Message> Connection::decoded() {
  try {
    return decoder_.next();
  } catch (const Error& e) {
    throw Error(e.kind(), "from " + peer_ + ": " + e.what());
  }
}

void Connection::fail_read(const ByteStream::Result& r) {
  switch (r.status) {
    case ByteStream::Status::Eof:
      if (decoder_.buffered() > 0) {
        throw Error(Error::Kind::PeerLost,
                    "from " + peer_ + ": byte " + std::to_string(decoder_.offset()) +
                        ": error: end of stream after " + decoder_.partial_description() +
                        ", expected the rest of the frame (the peer died or closed mid-frame)");
      }
      throw Error(Error::Kind::PeerLost, peer_ + " closed the connection or died (end of stream)");
    case ByteStream::Status::TimedOut:
      throw Error(Error::Kind::Timeout, "nothing from " + peer_ + " before the deadline");
    case ByteStream::Status::Stopped:
      throw Error(Error::Kind::Stopped, "stopped while waiting for " + peer_);
    case ByteStream::Status::Failed:
    case ByteStream::Status::Ok:
      break;
  }
  throw Error(Error::Kind::PeerLost, "cannot read from " + peer_ + ": " + r.error);
}

std::optional<MessageType> Connection::complete_type() {
  try {
    return decoder_.next_type();
  } catch (const Error& e) {
    throw Error(e.kind(), "from " + peer_ + ": " + e.what());
  }
}

template <class T>
std::optional<Message> Connection::receive_into_impl(T& into, Deadline deadline) {
  while (true) {
    if (complete_type()) {
      try {
        if (decoder_.next_into(into)) return std::nullopt;
      } catch (const Error& e) {
        throw Error(e.kind(), "from " + peer_ + ": " + e.what());
      }
      return decoded();
    }
    const ByteStream::Result r = stream_->read_some(in_, deadline);
    if (r.status != ByteStream::Status::Ok) fail_read(r);
    decoder_.feed(std::span(in_).first(r.bytes));
  }
}

std::optional<Message> Connection::receive_into(State& into, Deadline deadline) {
  return receive_into_impl(into, deadline);
}

std::optional<Message> Connection::receive_into(ProbeReply& into, Deadline deadline) {
  return receive_into_impl(into, deadline);
}

Message Connection::receive(Deadline deadline) {
  while (true) {
    if (auto m = decoded()) return std::move(*m);
    const ByteStream::Result r = stream_->read_some(in_, deadline);
    if (r.status != ByteStream::Status::Ok) fail_read(r);
    decoder_.feed(std::span(in_).first(r.bytes));
  }
}

std::optional<Message> Connection::poll() {
  while (true) {
    if (auto m = decoded()) return m;
    const ByteStream::Result r = stream_->read_available(in_);
    if (r.status != ByteStream::Status::Ok) fail_read(r);
    if (r.bytes == 0) return std::nullopt;
    decoder_.feed(std::span(in_).first(r.bytes));
  }
}

}  // namespace bondsim::ipc
