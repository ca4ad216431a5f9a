#pragma once
// Messages over a ByteStream: one encoded frame per write, an incremental decoder on
// the read side.  Every failure is an ipc::Error whose text starts with the peer's
// description, so a program can print it as is.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/messages.h"
#include "ipc/transport/byte_stream.h"
#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Connection {
 public:
  // `peer` names the other end for messages, e.g. "the client on pipe 'robot'".
  Connection(std::unique_ptr<ByteStream> stream, std::string peer);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Throws Error(PeerLost | Timeout | Stopped | Usage).
  void send(const Message& message, Deadline deadline);
  // Raw bytes, for tests that play a misbehaving peer.
  void send_bytes(std::span<const std::uint8_t> bytes, Deadline deadline);
  // The next message; throws Error(Malformed | PeerLost | Timeout | Stopped).
  Message receive(Deadline deadline);
  // A message if one is complete with what has arrived; never waits.
  std::optional<Message> poll();
  // Hot paths of the lock-step exchange: waits like receive(); if the message is a
  // STATE (a PROBE) it is decoded into `into`, reusing its storage, and nullopt is
  // returned; any other message is returned as it is.
  std::optional<Message> receive_into(State& into, Deadline deadline);
  std::optional<Message> receive_into(ProbeReply& into, Deadline deadline);

  const std::string& peer() const { return peer_; }
  // False until the first byte arrived: a peer that connects and leaves without a word
  // (a port probe, a client killed while connecting) is not a session.
  bool received_anything() const { return decoder_.offset() > 0 || decoder_.buffered() > 0; }

 private:
  [[noreturn]] void fail_read(const ByteStream::Result& r);
  template <class T>
  std::optional<Message> receive_into_impl(T& into, Deadline deadline);
  std::optional<MessageType> complete_type();
  std::optional<Message> decoded();

  std::unique_ptr<ByteStream> stream_;
  std::string peer_;
  FrameDecoder decoder_;
  std::vector<std::uint8_t> out_;
  std::vector<std::uint8_t> in_;
};

}  // namespace bondsim::ipc
