#pragma once
// Bytes -> messages, incrementally: a transport feeds whatever read() returned and takes
// out complete messages.  Pure (no I/O).  Every malformed frame is an Error(Malformed)
// whose text names the stream offset, what was found and what was expected; the header
// is checked field by field as bytes arrive, so a wrong magic is reported after four
// bytes and a huge length field before anything is allocated for the payload.  After an
// error the decoder stays failed: a byte stream has no way to find the next frame.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ipc/protocol/messages.h"

namespace bondsim::ipc {

class FrameDecoder {
 public:
  explicit FrameDecoder(std::uint32_t max_payload = kMaxPayload) : max_payload_(max_payload) {}

  void feed(std::span<const std::uint8_t> bytes);
  // The next complete message, or nullopt if more bytes are needed.  Throws Error(Malformed).
  std::optional<Message> next();
  // The type of the next message if it is complete (its header checked), else nullopt.
  std::optional<MessageType> next_type();
  // Hot paths: if the next complete message is a STATE (a PROBE), decodes it into
  // `into`, reusing its storage, and returns true; otherwise leaves it for next().
  bool next_into(State& into);
  bool next_into(ProbeReply& into);

  // Bytes of an incomplete frame held back; non-zero at end of stream means truncation.
  std::size_t buffered() const { return buf_.size() - start_; }
  // "17 of the 28 header bytes" / "40 of the 80 bytes of a STATE frame", for messages.
  std::string partial_description() const;
  // Stream offset of the first byte not yet consumed.
  std::uint64_t offset() const { return consumed_; }

 private:
  void check_header_prefix() const;  // throws on the first bad header field present
  template <class Parse>
  void parse_payload(Parse parse);   // of the complete frame next_type() has checked
  std::vector<std::uint8_t> buf_;
  std::size_t start_ = 0;
  std::uint64_t consumed_ = 0;
  std::uint32_t max_payload_;
};

// Decodes a buffer that must hold exactly one frame (tests, tools).
Message decode_frame(std::span<const std::uint8_t> bytes);

}  // namespace bondsim::ipc
