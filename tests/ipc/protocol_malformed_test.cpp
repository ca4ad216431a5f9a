// Each kind of malformed frame gets an Error(Malformed) that names the offset, what was
// found and what was expected, and nothing is allocated for an oversized length.
#include <gtest/gtest.h>

#include <bit>
#include <limits>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"

namespace bondsim::ipc {
namespace {

using Bytes = std::vector<std::uint8_t>;

void put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Feeds `bytes` after `prefix` valid frames and returns the error text.
std::string error_of(const Bytes& bytes, std::size_t feed_at_once = 0) {
  FrameDecoder d;
  try {
    if (feed_at_once == 0) {
      d.feed(bytes);
      while (d.next()) {}
    } else {
      for (std::size_t i = 0; i < bytes.size(); i += feed_at_once) {
        d.feed(std::span(bytes).subspan(i, std::min(feed_at_once, bytes.size() - i)));
        while (d.next()) {}
      }
    }
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Malformed);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(ProtocolMalformed, WrongMagicAfterFourBytes) {
  const Bytes garbage{'G', 'E', 'T', ' '};
  EXPECT_EQ(error_of(garbage),
            "byte 0: error: frame starting with 47 45 54 20 ('GET '), expected the magic 42 53 49 4d ('BSIM')");
  // Even one wrong byte is enough: garbage is not waited on.
  EXPECT_NE(error_of(Bytes{'X'}).find("frame starting with 58"), std::string::npos);
}

TEST(ProtocolMalformed, OffsetCountsPrecedingFrames) {
  Bytes b = encode(Bye{1});
  const std::size_t first = b.size();
  b.insert(b.end(), {'B', 'S', 'I', 'X'});
  EXPECT_EQ(error_of(b).rfind("byte " + std::to_string(first) + ": error:", 0), 0u);
}

TEST(ProtocolMalformed, WrongVersion) {
  Bytes b = encode(Bye{1});
  b[4] = 2;
  EXPECT_EQ(error_of(b), "byte 4: error: a BYE of protocol version 2, expected version 1 (only HELLO, WELCOME and "
                         "PROBE have a version-2 layout)");
  b[4] = 0;
  EXPECT_EQ(error_of(b), "byte 4: error: protocol version 0, expected version 1 or 2");
}

TEST(ProtocolMalformed, UnknownType) {
  Bytes b = encode(Bye{1});
  b[6] = 0x63;
  EXPECT_EQ(error_of(b), "byte 6: error: message type 0x0063, expected 1 (HELLO) to 7 (ERROR)");
  b[6] = 0;
  EXPECT_NE(error_of(b).find("message type 0x0000"), std::string::npos);
}

TEST(ProtocolMalformed, HugeLengthRejectedFromTheHeaderAlone) {
  Bytes b = encode(State{1, 0.0, {1.0}});
  put32(b, 8, 0xFFFFFFF0u);
  b.resize(12);  // no payload follows: the error must come before waiting for 4 GiB
  EXPECT_EQ(error_of(b), "byte 8: error: STATE payload length 4294967280, expected at most 1048576 bytes");
}

TEST(ProtocolMalformed, LengthJustOverTheBound) {
  Bytes b = encode(Bye{1});
  put32(b, 8, kMaxPayload + 1);
  EXPECT_NE(error_of(b).find("BYE payload length 1048577"), std::string::npos);
}

TEST(ProtocolMalformed, StateCountDisagreesWithLength) {
  Bytes b = encode(State{5, 0.1, {1.0, 2.0}});  // payload 4 + 16
  put32(b, kHeaderSize, 3);                     // claims 3 values (24 bytes) in 16
  EXPECT_EQ(error_of(b),
            "byte 28: error: STATE value count 3 that needs at least 24 bytes, but only 16 are left "
            "in the payload, expected a count consistent with the frame length");
}

TEST(ProtocolMalformed, HugeCountDoesNotAllocate) {
  Bytes b = encode(ProbeReply{5, 0.1, {}});
  put32(b, kHeaderSize, 0xFFFFFFFFu);
  EXPECT_NE(error_of(b).find("PROBE point count 4294967295"), std::string::npos);
}

TEST(ProtocolMalformed, TrailingBytesInPayload) {
  Bytes b = encode(State{5, 0.1, {1.0}});
  put32(b, 8, 12 + 3);
  b.insert(b.end(), {1, 2, 3});
  EXPECT_EQ(error_of(b),
            "byte 40: error: 3 trailing bytes after the STATE payload's last field, expected the "
            "payload to end there (its length field disagrees with its content)");
}

TEST(ProtocolMalformed, PayloadTooShortForItsStrings) {
  Bytes b = encode(Reject{"abc"});
  put32(b, 8, 4);  // u16 length says 3 bytes but only 2 follow within the payload
  b.resize(kHeaderSize + 4);
  // OFFSET is where the string begins (its length field, byte 28), as for bad UTF-8.
  EXPECT_EQ(error_of(b),
            "byte 28: error: REJECT reason of 3 bytes, but only 2 are left in the payload, expected a string "
            "within the payload (the length field disagrees with the content)");
}

TEST(ProtocolMalformed, NonUtf8Text) {
  Bytes b = encode(ErrorReport{1, "ab"});
  b[kHeaderSize + 2] = 0xC0;  // overlong lead byte
  EXPECT_EQ(error_of(b).rfind("byte 28: error: ERROR text that is not UTF-8", 0), 0u) << error_of(b);
}

TEST(ProtocolMalformed, NonFiniteTime) {
  Bytes b = encode(State{1, 0.0, {}});
  const auto nan = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < 8; ++i) b[20 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(nan >> (8 * i));
  EXPECT_EQ(error_of(b), "byte 20: error: a non-finite simulation time, expected a finite time in s");
}

TEST(ProtocolMalformed, SameErrorWhenFedInPieces) {
  Bytes b = encode(State{5, 0.1, {1.0, 2.0}});
  put32(b, kHeaderSize, 3);
  EXPECT_EQ(error_of(b, 1), error_of(b));
  EXPECT_EQ(error_of(b, 7), error_of(b));
}

TEST(ProtocolMalformed, TruncationIsDescribedNotDecoded) {
  const Bytes b = encode(State{5, 0.1, {1.0, 2.0}});
  for (std::size_t n = 0; n < b.size(); ++n) {
    FrameDecoder d;
    d.feed(std::span(b).first(n));
    EXPECT_FALSE(d.next().has_value()) << n;
    EXPECT_EQ(d.buffered(), n);
  }
  FrameDecoder d;
  d.feed(std::span(b).first(10));
  EXPECT_EQ(d.partial_description(), "10 of the 28 header bytes");
  d.feed(std::span(b).subspan(10, 30));
  EXPECT_EQ(d.partial_description(), "40 of the 48 bytes of a STATE frame");
  EXPECT_THROW(decode_frame(std::span(b).first(40)), Error);
}

TEST(ProtocolMalformed, DecoderStaysFailed) {
  FrameDecoder d;
  const Bytes junk{'J', 'U', 'N', 'K'};
  d.feed(junk);
  EXPECT_THROW(d.next(), Error);
  d.feed(encode(Bye{1}));
  EXPECT_THROW(d.next(), Error) << "no resynchronisation on a byte stream";
}

}  // namespace
}  // namespace bondsim::ipc
