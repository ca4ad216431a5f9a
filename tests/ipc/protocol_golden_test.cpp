// The worked examples of docs/protocol.md, byte for byte.  The hex was produced by an
// independent encoder written from the document's tables (Python's struct module), so
// this test checks the C++ encoder and decoder against the specification, not against
// themselves.  If a layout changes, the document, this file and kProtocolVersion change
// together.  The version-1 examples stay as they are: a session without contact pairs
// is version 1 byte for byte.
#include <gtest/gtest.h>

#include <sstream>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/encode.h"

namespace bondsim::ipc {
namespace {

std::vector<std::uint8_t> from_hex(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::uint8_t> out;
  unsigned v = 0;
  while (in >> std::hex >> v) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

struct Golden {
  Message message;
  std::string hex;
};

TEST(ProtocolGolden, DocumentedExamples) {
  const Golden cases[] = {
    {Hello{{{"q1_rad", "rad"}, {"q2_rad", "rad"}}, {"Point1"}, "", "bondsim"},
      "42 53 49 4d 01 00 01 00 35 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 02 00 00 00 "
      "06 00 71 31 5f 72 61 64 03 00 72 61 64 06 00 71 "
      "32 5f 72 61 64 03 00 72 61 64 01 00 00 00 06 00 "
      "50 6f 69 6e 74 31 00 00 07 00 62 6f 6e 64 73 69 "
      "6d"},
    {Welcome{{"rad", "rad"}, {"Point1"}, "bondsim-visual"},
      "42 53 49 4d 01 00 02 00 2a 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 02 00 00 00 "
      "03 00 72 61 64 03 00 72 61 64 01 00 00 00 06 00 "
      "50 6f 69 6e 74 31 0e 00 62 6f 6e 64 73 69 6d 2d "
      "76 69 73 75 61 6c"},
    {Reject{"token mismatch"},
      "42 53 49 4d 01 00 03 00 10 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 0e 00 74 6f "
      "6b 65 6e 20 6d 69 73 6d 61 74 63 68"},
    {State{1, 0.001, {0.5, -1.25}},
      "42 53 49 4d 01 00 04 00 14 00 00 00 01 00 00 00 "
      "00 00 00 00 fc a9 f1 d2 4d 62 50 3f 02 00 00 00 "
      "00 00 00 00 00 00 e0 3f 00 00 00 00 00 00 f4 bf"},
    {ProbeReply{1, 0.001, {{173.648, -984.808, 0.0}}},
      "42 53 49 4d 01 00 05 00 1c 00 00 00 01 00 00 00 "
      "00 00 00 00 fc a9 f1 d2 4d 62 50 3f 01 00 00 00 "
      "db f9 7e 6a bc b4 65 40 58 39 b4 c8 76 c6 8e c0 "
      "00 00 00 00 00 00 00 00"},
    {Bye{1000},
      "42 53 49 4d 01 00 06 00 00 00 00 00 e8 03 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00"},
    {ErrorReport{7, "scene failed"},
      "42 53 49 4d 01 00 07 00 0e 00 00 00 07 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 0c 00 73 63 "
      "65 6e 65 20 66 61 69 6c 65 64"},
  };
  for (const auto& g : cases) {
    SCOPED_TRACE(std::string(type_name(type_of(g.message))));
    const auto bytes = from_hex(g.hex);
    EXPECT_EQ(encode(g.message), bytes);
    EXPECT_EQ(decode_frame(bytes), g.message);
  }
}

// A session whose client asks for the contact pair "Tip": HELLO, WELCOME and PROBE of
// version 2 (docs/protocol.md, section 4.1).
TEST(ProtocolGolden, DocumentedContactExamples) {
  const ContactPoint tip{0.25, {173.5, -984.75, 0.0}, {173.75, -984.75, 0.0}, {1.0, 0.0, 0.0}};
  const Golden cases[] = {
    {Hello{{{"q1_rad", "rad"}, {"q2_rad", "rad"}}, {"Point1"}, "", "bondsim", {"Tip"}},
      "42 53 49 4d 02 00 01 00 3e 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 02 00 00 00 "
      "06 00 71 31 5f 72 61 64 03 00 72 61 64 06 00 71 "
      "32 5f 72 61 64 03 00 72 61 64 01 00 00 00 06 00 "
      "50 6f 69 6e 74 31 00 00 07 00 62 6f 6e 64 73 69 "
      "6d 01 00 00 00 03 00 54 69 70"},
    {Welcome{{"rad", "rad"}, {"Point1"}, "bondsim-visual", {"Tip"}},
      "42 53 49 4d 02 00 02 00 33 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 02 00 00 00 "
      "03 00 72 61 64 03 00 72 61 64 01 00 00 00 06 00 "
      "50 6f 69 6e 74 31 0e 00 62 6f 6e 64 73 69 6d 2d "
      "76 69 73 75 61 6c 01 00 00 00 03 00 54 69 70"},
    {ProbeReply{1, 0.001, {{173.648, -984.808, 0.0}}, {{tip}}},
      "42 53 49 4d 02 00 05 00 74 00 00 00 01 00 00 00 "
      "00 00 00 00 fc a9 f1 d2 4d 62 50 3f 01 00 00 00 "
      "db f9 7e 6a bc b4 65 40 58 39 b4 c8 76 c6 8e c0 "
      "00 00 00 00 00 00 00 00 01 00 00 00 01 00 00 00 "
      "00 00 00 00 00 00 d0 3f 00 00 00 00 00 b0 65 40 "
      "00 00 00 00 00 c6 8e c0 00 00 00 00 00 00 00 00 "
      "00 00 00 00 00 b8 65 40 00 00 00 00 00 c6 8e c0 "
      "00 00 00 00 00 00 00 00 00 00 00 00 00 00 f0 3f "
      "00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00"},
    {Reject{"contact pair 'Tap' is not declared by 'bondsim-visual', expected one of: Tip"},
      "42 53 49 4d 01 00 03 00 4e 00 00 00 00 00 00 00 "
      "00 00 00 00 00 00 00 00 00 00 00 00 4c 00 63 6f "
      "6e 74 61 63 74 20 70 61 69 72 20 27 54 61 70 27 "
      "20 69 73 20 6e 6f 74 20 64 65 63 6c 61 72 65 64 "
      "20 62 79 20 27 62 6f 6e 64 73 69 6d 2d 76 69 73 "
      "75 61 6c 27 2c 20 65 78 70 65 63 74 65 64 20 6f "
      "6e 65 20 6f 66 3a 20 54 69 70"},
  };
  for (const auto& g : cases) {
    SCOPED_TRACE(std::string(type_name(type_of(g.message))));
    const auto bytes = from_hex(g.hex);
    EXPECT_EQ(encode(g.message), bytes);
    EXPECT_EQ(decode_frame(bytes), g.message);
  }
  // The hot path's encoder writes the same PROBE.
  std::vector<std::uint8_t> fast;
  const Point3 probe{173.648, -984.808, 0.0};
  encode_probe(1, 0.001, std::span(&probe, 1), {{tip}}, fast);
  EXPECT_EQ(fast, from_hex(cases[2].hex));
}

}  // namespace
}  // namespace bondsim::ipc
