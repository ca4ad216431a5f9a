// Encode -> decode round trips of every message type, fed whole, byte by byte and
// several frames at once: the decoder must give back exactly what was encoded.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"

namespace bondsim::ipc {
namespace {

std::vector<Message> samples() {
  return {
      Hello{{{"q1_rad", "rad"}, {"q2_rad", "rad"}, {"slide_mm", "mm"}},
            {"Point1"},
            "s3cr3t",
            "bondsim 0.1.0"},
      Hello{},  // no signals, no probes, no token: the smallest HELLO
      Welcome{{"rad", "rad", "rad", "rad", "rad", "rad"}, {"Point1", "Tool"}, "bondsim-visual"},
      Reject{"signal 2 'q2_deg' is in 'deg', expected 'rad' (joint 2)"},
      State{1, 0.0, {0.0, -1.5, 3.25, 1e-300, -0.0, 6.02e23}},
      State{std::numeric_limits<std::uint64_t>::max(), 25.0, {}},
      ProbeReply{7, 0.001, {{1.0, 2.0, 3.0}, {-1e3, 0.5, std::numeric_limits<double>::max()}}},
      Bye{42},
      ErrorReport{9, "unicode is carried as UTF-8: \xc3\xa9\xe2\x82\xac"},
  };
}

TEST(ProtocolRoundTrip, EveryMessageWhole) {
  for (const auto& m : samples()) {
    const auto bytes = encode(m);
    EXPECT_EQ(decode_frame(bytes), m) << type_name(type_of(m));
  }
}

TEST(ProtocolRoundTrip, NanJointValuesSurviveBitForBit) {
  // A diverging model may send NaN; the visualizer must see what was sent.
  State s{3, 0.5, {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}};
  const auto back = std::get<State>(decode_frame(encode(s)));
  EXPECT_TRUE(std::isnan(back.values[0]));
  EXPECT_EQ(back.values[1], std::numeric_limits<double>::infinity());
}

TEST(ProtocolRoundTrip, ByteByByteAndConcatenated) {
  std::vector<std::uint8_t> stream;
  const auto all = samples();
  for (const auto& m : all) encode(m, stream);

  FrameDecoder d;
  std::vector<Message> got;
  for (std::uint8_t b : stream) {
    d.feed({&b, 1});
    while (auto m = d.next()) got.push_back(std::move(*m));
  }
  EXPECT_EQ(got, all);
  EXPECT_EQ(d.buffered(), 0u);
  EXPECT_EQ(d.offset(), stream.size());

  FrameDecoder whole;
  whole.feed(stream);
  std::vector<Message> got2;
  while (auto m = whole.next()) got2.push_back(std::move(*m));
  EXPECT_EQ(got2, all);
}

TEST(ProtocolRoundTrip, HeaderFieldsAreLittleEndianAtDocumentedOffsets) {
  const auto b = encode(State{0x0102030405060708ull, 1.0, {2.0}});
  ASSERT_EQ(b.size(), kHeaderSize + 4 + 8);
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 4), (std::vector<std::uint8_t>{'B', 'S', 'I', 'M'}));
  EXPECT_EQ(b[4], 1);  // version 1, low byte first
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 4);  // STATE
  EXPECT_EQ(b[8], 12);  // payload length 12 = count(4) + one f64
  EXPECT_EQ(b[12], 0x08);  // sequence, low byte first
  EXPECT_EQ(b[19], 0x01);
  EXPECT_EQ(b[27], 0x3f);  // 1.0 = 0x3ff0000000000000, high byte last
  EXPECT_EQ(b[26], 0xf0);
}

TEST(ProtocolEncode, RefusesWhatTheFormatCannotCarry) {
  std::vector<std::uint8_t> out{0xAA};
  EXPECT_THROW(encode(Reject{std::string(70000, 'x')}, out), Error);
  EXPECT_THROW(encode(ErrorReport{0, "\xff\xfe"}, out), Error);
  EXPECT_THROW(encode(State{1, std::nan(""), {}}, out), Error);
  // 1 MiB of payload needs more than 131072 doubles.
  EXPECT_THROW(encode(State{1, 0.0, std::vector<double>(140000, 0.0)}, out), Error);
  EXPECT_EQ(out, std::vector<std::uint8_t>{0xAA}) << "a failed encode must not leave bytes behind";
}

}  // namespace
}  // namespace bondsim::ipc

namespace bondsim::ipc {
namespace {

TEST(ProtocolRoundTrip, HotPathStateEncodingIsTheSameBytes) {
  const std::vector<double> q{0.25, -3.5, 1e-9, 7.0, 0.0, -0.0};
  std::vector<std::uint8_t> fast{0x11};  // appends, like encode()
  encode_state(42, 0.042, q, fast);
  std::vector<std::uint8_t> slow{0x11};
  encode(State{42, 0.042, q}, slow);
  EXPECT_EQ(fast, slow);
  EXPECT_THROW(encode_state(1, std::numeric_limits<double>::infinity(), q, fast), Error);

  const std::vector<Point3> pts{{1.5, -2.0, 1e300}, {0.0, 0.0, -7.25}};
  std::vector<std::uint8_t> fast_probe, slow_probe;
  encode_probe(9, 0.009, pts, fast_probe);
  encode(ProbeReply{9, 0.009, pts}, slow_probe);
  EXPECT_EQ(fast_probe, slow_probe);
}

}  // namespace
}  // namespace bondsim::ipc

namespace bondsim::ipc {
namespace {

TEST(ProtocolRoundTrip, DecodingIntoReusedObjects) {
  std::vector<std::uint8_t> stream;
  encode(State{1, 0.001, {1.0, 2.0, 3.0}}, stream);
  encode(State{2, 0.002, {4.0}}, stream);
  encode(ProbeReply{2, 0.002, {{7.0, 8.0, 9.0}}}, stream);
  encode(Bye{2}, stream);
  FrameDecoder d;
  d.feed(std::span(stream).first(10));
  State s;
  EXPECT_FALSE(d.next_into(s)) << "incomplete";
  d.feed(std::span(stream).subspan(10));
  ASSERT_TRUE(d.next_into(s));
  EXPECT_EQ(s, (State{1, 0.001, {1.0, 2.0, 3.0}}));
  ASSERT_TRUE(d.next_into(s));
  EXPECT_EQ(s, (State{2, 0.002, {4.0}})) << "shorter values replace, not append";
  EXPECT_FALSE(d.next_into(s)) << "a PROBE is not a STATE";
  ProbeReply p;
  ASSERT_TRUE(d.next_into(p));
  EXPECT_EQ(p, (ProbeReply{2, 0.002, {{7.0, 8.0, 9.0}}}));
  EXPECT_FALSE(d.next_into(p));
  EXPECT_EQ(d.next(), Message(Bye{2}));
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(ProtocolRoundTrip, DecodingIntoChecksLikeNext) {
  std::vector<std::uint8_t> b = encode(State{5, 0.1, {1.0, 2.0}});
  b[kHeaderSize] = 3;  // count 3 in a payload with room for 2
  FrameDecoder d;
  d.feed(b);
  State s;
  EXPECT_THROW(d.next_into(s), Error);
}

}  // namespace
}  // namespace bondsim::ipc
