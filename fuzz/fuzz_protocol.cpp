// The protocol decoder on arbitrary bytes (docs/protocol.md).  The first byte chooses:
// even, the rest is one frame (decode_frame); odd, it is a whole session's byte stream,
// fed to one FrameDecoder in chunks of (byte >> 1) + 1 bytes as a socket would deliver
// it, and drained after each chunk with the calls the transports use.
//
// Checked beyond "no crash, no leak, no UB": every failure is Error::Kind::Malformed
// with the documented text `byte OFFSET: error: ...` and OFFSET inside what was fed;
// every decoded frame re-encodes to exactly its bytes (one encoding per message).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"

namespace {

using bondsim::ipc::Error;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_protocol: %s\n", what.c_str());
  std::abort();
}

void check_error(const Error& e, std::size_t fed) {
  if (e.kind() != Error::Kind::Malformed) fail(std::string("not a Malformed error: ") + e.what());
  const std::string text = e.what();
  unsigned long long at = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "byte %llu: error: %n", &at, &used) != 1 || used == 0)
    fail("not of the form 'byte OFFSET: error: ...': " + text);
  if (at > fed) fail("offset beyond the bytes fed (" + std::to_string(fed) + "): " + text);
}

void check_roundtrip(const bondsim::ipc::Message& m, std::span<const std::uint8_t> frame) {
  std::vector<std::uint8_t> again;
  bondsim::ipc::encode(m, again);
  if (again.size() != frame.size() || !std::equal(again.begin(), again.end(), frame.begin()))
    fail("a decoded frame of " + std::to_string(frame.size()) + " bytes re-encodes to " +
         std::to_string(again.size()) + " other bytes");
}

void single_frame(std::span<const std::uint8_t> bytes) {
  try {
    const bondsim::ipc::Message m = bondsim::ipc::decode_frame(bytes);
    check_roundtrip(m, bytes);
  } catch (const Error& e) {
    check_error(e, bytes.size());
  }
}

void session(std::span<const std::uint8_t> bytes, std::size_t chunk) {
  bondsim::ipc::FrameDecoder d;
  bondsim::ipc::State state;
  bondsim::ipc::ProbeReply probe;
  std::size_t fed = 0;
  try {
    while (fed < bytes.size()) {
      const std::size_t n = std::min(chunk, bytes.size() - fed);
      d.feed(bytes.subspan(fed, n));
      fed += n;
      while (true) {
        const std::uint64_t start = d.offset();
        const auto type = d.next_type();
        if (!type) break;
        // The hot paths decode STATE and PROBE into reused storage, the rest by value.
        if (*type == bondsim::ipc::MessageType::State && d.next_into(state)) {
          check_roundtrip(state, bytes.subspan(start, d.offset() - start));
        } else if (*type == bondsim::ipc::MessageType::Probe && d.next_into(probe)) {
          check_roundtrip(probe, bytes.subspan(start, d.offset() - start));
        } else {
          const auto m = d.next();
          if (!m) fail("next() found no frame where next_type() found one");
          check_roundtrip(*m, bytes.subspan(start, d.offset() - start));
        }
      }
    }
    if (d.buffered() > 0) (void)d.partial_description();  // the end-of-stream message
  } catch (const Error& e) {
    check_error(e, fed);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  if ((data[0] & 1) == 0) {
    single_frame(bytes);
  } else {
    session(bytes, static_cast<std::size_t>(data[0] >> 1) + 1);
  }
  return 0;
}
