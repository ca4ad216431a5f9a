// Random, truncated and mutated byte streams into the decoder (fixed seeds, so a failure
// reproduces).  The property: the decoder never crashes or over-allocates, and every
// outcome is one of "need more bytes", a message that re-encodes to the very bytes it
// was decoded from, or an Error(Malformed) whose text follows the documented form.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "ipc/protocol/decode.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"

namespace bondsim::ipc {
namespace {

using Bytes = std::vector<std::uint8_t>;

Message random_message(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> type(1, 7), small(0, 8);
  std::uniform_real_distribution<double> val(-1e4, 1e4);
  auto word = [&] {
    std::string s;
    const int n = small(rng);
    for (int i = 0; i < n; ++i) s += static_cast<char>('a' + small(rng));
    return s;
  };
  const std::uint64_t seq = rng();
  switch (type(rng)) {
    case 1: {
      Hello h;
      for (int i = small(rng); i > 0; --i) h.signals.push_back({word(), word()});
      for (int i = small(rng); i > 0; --i) h.probes.push_back(word());
      h.token = word();
      h.software = word();
      for (int i = small(rng) - 4; i > 0; --i) h.contacts.push_back(word());  // version 2 in 4 of 9
      return h;
    }
    case 2: {
      Welcome w;
      for (int i = small(rng); i > 0; --i) w.joint_units.push_back(word());
      for (int i = small(rng); i > 0; --i) w.probes.push_back(word());
      w.software = word();
      for (int i = small(rng) - 4; i > 0; --i) w.contacts.push_back(word());
      return w;
    }
    case 3: return Reject{word()};
    case 4: {
      State s{seq, val(rng), {}};
      for (int i = small(rng); i > 0; --i) s.values.push_back(val(rng));
      return s;
    }
    case 5: {
      ProbeReply p{seq, val(rng), {}};
      for (int i = small(rng); i > 0; --i) p.points.push_back({val(rng), val(rng), val(rng)});
      for (int i = small(rng) - 5; i > 0; --i) {
        PairContacts pair;
        for (int k = 1 + small(rng) % 4; k > 0; --k) {
          pair.push_back({val(rng), {val(rng), val(rng), val(rng)}, {val(rng), val(rng), val(rng)},
                          {val(rng), val(rng), val(rng)}});
        }
        p.contacts.push_back(std::move(pair));
      }
      return p;
    }
    case 6: return Bye{seq};
    default: return ErrorReport{seq, word()};
  }
}

struct Outcomes {
  int messages = 0;  // decoded and re-encoded identically
  int errors = 0;    // well-formed Error(Malformed)
};

// Runs the decoder over `stream` in random-sized pieces, asserting the property.
void check_stream(const Bytes& stream, std::mt19937_64& rng, Outcomes& out) {
  FrameDecoder d;
  std::uniform_int_distribution<std::size_t> piece(1, 64);
  std::size_t fed = 0;
  try {
    while (fed < stream.size()) {
      const std::size_t n = std::min(piece(rng), stream.size() - fed);
      d.feed(std::span(stream).subspan(fed, n));
      fed += n;
      while (true) {
        const std::uint64_t before = d.offset();
        auto m = d.next();
        if (!m) break;
        // A decoded message is exactly the bytes it came from.
        const Bytes again = encode(*m);
        ASSERT_LE(before + again.size(), stream.size());
        ASSERT_TRUE(std::equal(again.begin(), again.end(), stream.begin() + static_cast<std::ptrdiff_t>(before)))
            << "message at byte " << before << " does not re-encode to its bytes";
        ++out.messages;
      }
    }
    EXPECT_LE(d.buffered(), std::max<std::size_t>(kHeaderSize, stream.size()));
  } catch (const Error& e) {
    ASSERT_EQ(e.kind(), Error::Kind::Malformed);
    const std::string w = e.what();
    ASSERT_EQ(w.rfind("byte ", 0), 0u) << w;
    ASSERT_NE(w.find(": error: "), std::string::npos) << w;
    ASSERT_NE(w.find(", expected "), std::string::npos) << w;
    ++out.errors;
  }
}

TEST(ProtocolFuzz, RandomBytes) {
  std::mt19937_64 rng(20240501);
  std::uniform_int_distribution<std::size_t> len(0, 200);
  std::uniform_int_distribution<int> byte(0, 255);
  Outcomes out;
  for (int i = 0; i < 5000; ++i) {
    Bytes b(len(rng));
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    // Half the cases start with a valid magic and version (1 or 2), so the deeper checks run.
    if (i % 2 == 0 && b.size() >= 6) {
      b[0] = 'B', b[1] = 'S', b[2] = 'I', b[3] = 'M', b[4] = static_cast<std::uint8_t>(1 + (i / 2) % 2), b[5] = 0;
    }
    check_stream(b, rng, out);
    if (HasFatalFailure()) return;
  }
  // Random bytes almost never make a frame; most cases must end in an error.
  EXPECT_GT(out.errors, 4000);
}

TEST(ProtocolFuzz, MutatedValidStreams) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> count(1, 5), byte(0, 255), nflips(1, 4);
  Outcomes out;
  for (int i = 0; i < 5000; ++i) {
    Bytes b;
    for (int k = count(rng); k > 0; --k) encode(random_message(rng), b);
    std::uniform_int_distribution<std::size_t> pos(0, b.size() - 1);
    for (int k = nflips(rng); k > 0; --k) b[pos(rng)] = static_cast<std::uint8_t>(byte(rng));
    check_stream(b, rng, out);
    if (HasFatalFailure()) return;
  }
  // Both branches of the property must be exercised, or the test proves little: flips
  // in payload values decode (and must re-encode exactly), flips in structure fail.
  std::printf("mutated streams: %d messages decoded, %d errors\n", out.messages, out.errors);
  EXPECT_GT(out.messages, 2000);
  EXPECT_GT(out.errors, 1000);
}

TEST(ProtocolFuzz, TruncatedValidStreamsNeverYieldAPartialMessage) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 3000; ++i) {
    const Message m = random_message(rng);
    const Bytes b = encode(m);
    std::uniform_int_distribution<std::size_t> cut(0, b.size() - 1);
    const std::size_t n = cut(rng);
    FrameDecoder d;
    d.feed(std::span(b).first(n));
    ASSERT_FALSE(d.next().has_value()) << "a frame cut at " << n << " of " << b.size() << " decoded";
    d.feed(std::span(b).subspan(n));
    auto whole = d.next();
    ASSERT_TRUE(whole.has_value());
    ASSERT_EQ(*whole, m);
  }
}

}  // namespace
}  // namespace bondsim::ipc
