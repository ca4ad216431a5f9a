// The version-2 frames that carry contact pairs: round trips (whole, byte by byte, into
// reused storage, mixed with version-1 frames), the version rule (2 exactly where pairs
// are carried), and each malformed contact field rejected with its offset.
#include <gtest/gtest.h>

#include <cmath>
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
std::uint32_t get32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} | (std::uint32_t{b[at + 1]} << 8) | (std::uint32_t{b[at + 2]} << 16) |
         (std::uint32_t{b[at + 3]} << 24);
}

std::string error_of(const Bytes& bytes) {
  try {
    FrameDecoder d;
    d.feed(bytes);
    while (d.next()) {}
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Malformed);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

ContactPoint point(double d, double x) {
  return {d, {x, 1.0, 2.0}, {x + d, 1.0, 2.0}, {1.0, 0.0, 0.0}};
}

// A PROBE of one probe point and two pairs: "Tip" with 1 point, "Box" with a manifold of 4.
ProbeReply two_pairs() {
  return ProbeReply{3, 0.003, {{1.0, 2.0, 3.0}},
                    {{point(0.5, 10.0)}, {point(-0.1, 1.0), point(-0.2, 2.0), point(-0.3, 3.0), point(-0.4, 4.0)}}};
}

// Payload offsets of two_pairs(): probe count(4) + one point(24), pair count, then pairs.
constexpr std::size_t kPairCountAt = kHeaderSize + 4 + 24;
constexpr std::size_t kFirstPairAt = kPairCountAt + 4;
constexpr std::size_t kSecondPairAt = kFirstPairAt + 4 + kContactPointBytes;

std::vector<Message> samples() {
  return {
      Hello{{{"q1_rad", "rad"}}, {"Point1"}, "", "bondsim", {"Tip", "Box"}},
      Welcome{{"rad"}, {"Point1"}, "bondsim-visual", {"Tip", "Box"}},
      State{3, 0.003, {0.25}},
      two_pairs(),
      ProbeReply{4, 0.004, {}, {{point(1e300, -1e300)}}},  // no probes, one pair
      ProbeReply{5, 0.005, {{1.0, 2.0, 3.0}}},            // a version-1 PROBE between them
      Bye{5},
  };
}

TEST(ProtocolContacts, RoundTripWholeAndByteByByte) {
  Bytes stream;
  for (const auto& m : samples()) {
    EXPECT_EQ(decode_frame(encode(m)), m) << type_name(type_of(m));
    encode(m, stream);
  }
  FrameDecoder d;
  std::vector<Message> got;
  for (std::uint8_t b : stream) {
    d.feed({&b, 1});
    while (auto m = d.next()) got.push_back(std::move(*m));
  }
  EXPECT_EQ(got, samples());
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(ProtocolContacts, VersionTwoExactlyWhereContactsAreCarried) {
  const auto version = [](const Message& m) { return encode(m)[4]; };
  EXPECT_EQ(version(Hello{{}, {}, "", "", {"Tip"}}), 2);
  EXPECT_EQ(version(Hello{}), 1);
  EXPECT_EQ(version(Welcome{{}, {}, "", {"Tip"}}), 2);
  EXPECT_EQ(version(Welcome{}), 1);
  EXPECT_EQ(version(two_pairs()), 2);
  EXPECT_EQ(version(ProbeReply{1, 0.0, {{1.0, 2.0, 3.0}}}), 1);
  // The version-2 payload is the version-1 payload with the pairs appended.
  Hello h{{{"q1_rad", "rad"}}, {"Point1"}, "tok", "bondsim"};
  const Bytes v1 = encode(h);
  h.contacts = {"Tip"};
  const Bytes v2 = encode(h);
  ASSERT_EQ(v2.size(), v1.size() + 4 + 2 + 3);
  EXPECT_TRUE(std::equal(v1.begin() + kHeaderSize, v1.end(), v2.begin() + kHeaderSize));
}

TEST(ProtocolContacts, NanAndInfinityInContactsSurviveBitForBit) {
  // As probe coordinates: the wire passes any f64, the receiver judges it.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ProbeReply p{1, 0.0, {}, {{ContactPoint{nan, {nan, 0.0, 0.0}, {0.0, -std::numeric_limits<double>::infinity(), 0.0},
                                          {0.0, 0.0, 1.0}}}}};
  const auto back = std::get<ProbeReply>(decode_frame(encode(p)));
  ASSERT_EQ(back.contacts.size(), 1u);
  ASSERT_EQ(back.contacts[0].size(), 1u);
  EXPECT_TRUE(std::isnan(back.contacts[0][0].distance));
  EXPECT_TRUE(std::isnan(back.contacts[0][0].on_a.x));
  EXPECT_EQ(back.contacts[0][0].on_b.y, -std::numeric_limits<double>::infinity());
}

TEST(ProtocolContacts, HotPathEncodingIsTheSameBytes) {
  const ProbeReply p = two_pairs();
  Bytes fast{0x11}, slow{0x11};
  encode_probe(p.seq, p.t, p.points, p.contacts, fast);
  encode(p, slow);
  EXPECT_EQ(fast, slow);
  Bytes v1_fast, v1_slow;
  encode_probe(p.seq, p.t, p.points, {}, v1_fast);
  encode(ProbeReply{p.seq, p.t, p.points}, v1_slow);
  EXPECT_EQ(v1_fast, v1_slow) << "no pairs: the version-1 PROBE";
}

TEST(ProtocolContacts, DecodingIntoReusedStorage) {
  Bytes stream;
  encode(two_pairs(), stream);
  encode(ProbeReply{4, 0.004, {{1.0, 2.0, 3.0}}, {{point(7.0, 0.0)}}}, stream);
  encode(ProbeReply{5, 0.005, {{1.0, 2.0, 3.0}}}, stream);
  FrameDecoder d;
  d.feed(stream);
  ProbeReply p;
  ASSERT_TRUE(d.next_into(p));
  EXPECT_EQ(p, two_pairs());
  ASSERT_TRUE(d.next_into(p));
  EXPECT_EQ(p, (ProbeReply{4, 0.004, {{1.0, 2.0, 3.0}}, {{point(7.0, 0.0)}}})) << "fewer pairs replace, not append";
  ASSERT_TRUE(d.next_into(p));
  EXPECT_TRUE(p.contacts.empty()) << "a version-1 PROBE carries no contacts";
}

TEST(ProtocolContacts, EncoderRefusesPairsTheFormatCannotCarry) {
  Bytes out{0xAA};
  EXPECT_THROW(encode(ProbeReply{1, 0.0, {}, {{}}}, out), Error);
  EXPECT_THROW(encode(ProbeReply{1, 0.0, {}, {PairContacts(kMaxContactPoints + 1)}}, out), Error);
  EXPECT_THROW(encode_probe(1, 0.0, {}, {{point(1.0, 0.0)}, {}}, out), Error);
  EXPECT_EQ(out, Bytes{0xAA}) << "a failed encode must not leave bytes behind";
  EXPECT_NO_THROW(encode(ProbeReply{1, 0.0, {}, {PairContacts(kMaxContactPoints)}}, out));
}

TEST(ProtocolMalformedContacts, VersionTwoOnlyForFramesWithAVersionTwoLayout) {
  Bytes b = encode(State{1, 0.0, {1.0}});
  b[4] = 2;
  EXPECT_EQ(error_of(b),
            "byte 4: error: a STATE of protocol version 2, expected version 1 (only HELLO, WELCOME and PROBE "
            "have a version-2 layout)");
  b = encode(Bye{1});
  b[4] = 3;
  EXPECT_EQ(error_of(b), "byte 4: error: protocol version 3, expected version 1 or 2");
}

TEST(ProtocolMalformedContacts, VersionTwoFrameWithoutPairs) {
  // A version-1 HELLO relabelled 2 lacks the pair count: the payload ends first.
  Bytes b = encode(Hello{{}, {}, "", "x"});
  b[4] = 2;
  EXPECT_NE(error_of(b).find("HELLO payload with only 0 bytes left for its contact pair count"), std::string::npos);
  // A zero pair count has a version-1 encoding, so it is not a version-2 frame.
  Bytes w = encode(Welcome{{}, {}, "", {"Tip"}});
  const std::size_t count_at = w.size() - 4 - 2 - 3;
  w.resize(count_at + 4);
  put32(w, count_at, 0);
  put32(w, 8, static_cast<std::uint32_t>(w.size() - kHeaderSize));
  EXPECT_EQ(error_of(w), "byte " + std::to_string(count_at) +
                             ": error: a version-2 WELCOME with 0 contact pairs, expected at least one (a frame "
                             "without contact pairs is version 1)");
}

TEST(ProtocolMalformedContacts, PairCountDisagreesWithLength) {
  Bytes b = encode(two_pairs());
  // The pairs take 84 + 324 = 408 bytes.  Six pairs need at least 6 x 84: refused at once.
  put32(b, kPairCountAt, 6);
  EXPECT_EQ(error_of(b), "byte " + std::to_string(kPairCountAt) +
                             ": error: PROBE contact pair count 6 that needs at least 504 bytes, but only 408 "
                             "are left in the payload, expected a count consistent with the frame length");
  // Three would fit by the minimum; the third pair finds the payload over.
  put32(b, kPairCountAt, 3);
  EXPECT_EQ(error_of(b), "byte " + std::to_string(b.size()) +
                             ": error: PROBE payload with only 0 bytes left for its contact point count, expected "
                             "4 bytes (the length field disagrees with the content)");
  put32(b, kPairCountAt, 0xFFFFFFFFu);
  EXPECT_NE(error_of(b).find("PROBE contact pair count 4294967295 that needs at least"), std::string::npos)
      << "a huge count is refused before anything is allocated";
}

TEST(ProtocolMalformedContacts, PointCountOutOfBounds) {
  Bytes b = encode(two_pairs());
  ASSERT_EQ(get32(b, kSecondPairAt), 4u);
  put32(b, kSecondPairAt, 0);
  EXPECT_EQ(error_of(b).substr(0, error_of(b).find(", expected")),
            "byte " + std::to_string(kSecondPairAt) + ": error: PROBE contact pair 2 with 0 points");
  EXPECT_NE(error_of(b).find("expected 1 to 16"), std::string::npos);
  // A count above the bound that the payload could hold is still refused.
  const ProbeReply big{1, 0.0, {}, {PairContacts(kMaxContactPoints)}};
  Bytes c = encode(big);
  c.insert(c.end(), kContactPointBytes, 0);
  put32(c, 8, static_cast<std::uint32_t>(c.size() - kHeaderSize));
  put32(c, kHeaderSize + 8, kMaxContactPoints + 1);
  EXPECT_EQ(error_of(c), "byte " + std::to_string(kHeaderSize + 8) +
                             ": error: PROBE contact pair 1 with 17 points, expected 1 to 16");
  // A count the payload cannot hold is a length disagreement.
  put32(b, kSecondPairAt, 5);
  EXPECT_NE(error_of(b).find("PROBE contact point count 5 that needs at least 400 bytes, but only 320"),
            std::string::npos);
}

TEST(ProtocolMalformedContacts, TruncatedAndTrailingPayloads) {
  Bytes b = encode(two_pairs());
  // One f64 short: the last pair's count no longer fits what is left.
  Bytes short_b(b.begin(), b.end() - 8);
  put32(short_b, 8, get32(b, 8) - 8);
  EXPECT_NE(error_of(short_b).find("PROBE contact point count 4 that needs at least 320 bytes, but only 312"),
            std::string::npos);
  Bytes long_b = b;
  long_b.insert(long_b.end(), {1, 2});
  put32(long_b, 8, get32(b, 8) + 2);
  EXPECT_EQ(error_of(long_b), "byte " + std::to_string(b.size()) +
                                  ": error: 2 trailing bytes after the PROBE payload's last field, expected the "
                                  "payload to end there (its length field disagrees with its content)");
}

TEST(ProtocolMalformedContacts, PairNamesAreCheckedText) {
  Bytes b = encode(Hello{{}, {}, "", "", {"Tip"}});
  b[b.size() - 1] = 0xFF;
  EXPECT_NE(error_of(b).find("HELLO contact pair name that is not UTF-8"), std::string::npos);
  Bytes c = encode(Welcome{{}, {}, "", {"Tip"}});
  put32(c, c.size() - 9, 2);  // two names announced, one present
  EXPECT_NE(error_of(c).find("WELCOME payload with only 0 bytes left for its contact pair name"), std::string::npos);
}

}  // namespace
}  // namespace bondsim::ipc
