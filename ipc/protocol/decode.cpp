#include "ipc/protocol/decode.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>

#include "ipc/protocol/error.h"
#include "ipc/protocol/wire.h"

namespace bondsim::ipc {

namespace {

// Header field offsets (docs/protocol.md, "Frame header").
constexpr std::size_t kVersionAt = 4;
constexpr std::size_t kTypeAt = 6;
constexpr std::size_t kLengthAt = 8;
constexpr std::size_t kSeqAt = 12;
constexpr std::size_t kTimeAt = 20;

std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
std::uint64_t le64(const std::uint8_t* p) {
  return std::uint64_t{le32(p)} | (std::uint64_t{le32(p + 4)} << 32);
}

std::string hex16(std::uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}

// Version 2 frames are the ones that carry contact pairs: at least one (a frame without
// any is version 1), so each message has a single encoding.
std::uint32_t pair_count(WireReader& r, std::string_view frame, std::size_t min_pair_bytes) {
  const std::uint64_t at = r.offset();
  const std::uint32_t n = r.count("contact pair count", min_pair_bytes);
  if (n == 0) {
    throw_malformed(at, "a version-2 " + std::string(frame) + " with 0 contact pairs",
                    "at least one (a frame without contact pairs is version 1)");
  }
  return n;
}

std::vector<std::string> read_pair_names(WireReader& r, std::string_view frame) {
  const std::uint32_t n = pair_count(r, frame, 2);
  std::vector<std::string> names;
  names.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) names.push_back(r.str("contact pair name"));
  return names;
}

Point3 read_point(WireReader& r, std::string_view x, std::string_view y, std::string_view z) {
  Point3 p;
  p.x = r.f64(x);
  p.y = r.f64(y);
  p.z = r.f64(z);
  return p;
}

// Into existing storage (the hot path reuses it).  Values are any f64, as probe
// coordinates are: the receiver judges them.
void read_contacts(WireReader& r, std::vector<PairContacts>& contacts) {
  const std::uint32_t n = pair_count(r, "PROBE", 4 + kContactPointBytes);
  contacts.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint64_t at = r.offset();
    const std::uint32_t k = r.count("contact point count", kContactPointBytes);
    if (k < 1 || k > kMaxContactPoints) {
      throw_malformed(at, "PROBE contact pair " + std::to_string(i + 1) + " with " + std::to_string(k) + " points",
                      "1 to " + std::to_string(kMaxContactPoints));
    }
    PairContacts& pair = contacts[i];
    pair.resize(k);
    for (ContactPoint& c : pair) {
      c.distance = r.f64("contact distance");
      c.on_a = read_point(r, "contact a x", "contact a y", "contact a z");
      c.on_b = read_point(r, "contact b x", "contact b y", "contact b z");
      c.normal = read_point(r, "contact normal x", "contact normal y", "contact normal z");
    }
  }
}

Hello read_hello(WireReader& r, std::uint16_t version) {
  Hello m;
  const std::uint32_t n = r.count("signal count", 4);  // two empty strings at least
  m.signals.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Signal s;
    s.name = r.str("signal name");
    s.unit = r.str("signal unit");
    m.signals.push_back(std::move(s));
  }
  const std::uint32_t np = r.count("probe count", 2);
  m.probes.reserve(np);
  for (std::uint32_t i = 0; i < np; ++i) m.probes.push_back(r.str("probe name"));
  m.token = r.str("token");
  m.software = r.str("software");
  if (version == kContactsVersion) m.contacts = read_pair_names(r, "HELLO");
  return m;
}

Welcome read_welcome(WireReader& r, std::uint16_t version) {
  Welcome m;
  const std::uint32_t n = r.count("joint count", 2);
  m.joint_units.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) m.joint_units.push_back(r.str("joint unit"));
  const std::uint32_t np = r.count("probe count", 2);
  m.probes.reserve(np);
  for (std::uint32_t i = 0; i < np; ++i) m.probes.push_back(r.str("probe name"));
  m.software = r.str("software");
  if (version == kContactsVersion) m.contacts = read_pair_names(r, "WELCOME");
  return m;
}

// Into an existing object, so a caller that decodes one STATE or PROBE after the other
// reuses its storage.
void read_state(WireReader& r, std::uint64_t seq, double t, State& m) {
  m.seq = seq;
  m.t = t;
  const std::uint32_t n = r.count("value count", 8);
  m.values.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) m.values[i] = r.f64("joint value");
}

void read_probe(WireReader& r, std::uint16_t version, std::uint64_t seq, double t, ProbeReply& m) {
  m.seq = seq;
  m.t = t;
  const std::uint32_t n = r.count("point count", 24);
  m.points.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Point3& p = m.points[i];
    p.x = r.f64("probe x");
    p.y = r.f64("probe y");
    p.z = r.f64("probe z");
  }
  if (version == kContactsVersion) {
    read_contacts(r, m.contacts);
  } else {
    m.contacts.clear();
  }
}

bool has_version_2_layout(std::uint16_t type) {
  const auto t = static_cast<MessageType>(type);
  return t == MessageType::Hello || t == MessageType::Welcome || t == MessageType::Probe;
}

}  // namespace

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  // Drop consumed bytes once they dominate, so the buffer stays about one frame long.
  if (start_ > 0 && start_ >= buf_.size() / 2) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
}

void FrameDecoder::check_header_prefix() const {
  const std::uint8_t* h = buf_.data() + start_;
  const std::size_t have = buffered();
  const std::size_t magic_have = std::min(have, kMagic.size());
  if (!std::equal(h, h + magic_have, kMagic.begin())) {
    throw_malformed(consumed_,
                    "frame starting with " + show_bytes({h, std::min<std::size_t>(have, 4)}),
                    "the magic 42 53 49 4d ('BSIM')");
  }
  if (have >= kVersionAt + 2) {
    const std::uint16_t version = le16(h + kVersionAt);
    if (version < kProtocolVersion || version > kLatestVersion) {
      throw_malformed(consumed_ + kVersionAt, "protocol version " + std::to_string(version),
                      "version " + std::to_string(kProtocolVersion) + " or " + std::to_string(kLatestVersion));
    }
  }
  if (have >= kTypeAt + 2) {
    const std::uint16_t type = le16(h + kTypeAt);
    if (type < kFirstType || type > kLastType) {
      throw_malformed(consumed_ + kTypeAt, "message type " + hex16(type),
                      "1 (HELLO) to 7 (ERROR)");
    }
    const std::uint16_t version = le16(h + kVersionAt);
    if (version == kContactsVersion && !has_version_2_layout(type)) {
      throw_malformed(consumed_ + kVersionAt,
                      "a " + std::string(type_name(static_cast<MessageType>(type))) + " of protocol version 2",
                      "version 1 (only HELLO, WELCOME and PROBE have a version-2 layout)");
    }
  }
  if (have >= kLengthAt + 4) {
    const std::uint32_t length = le32(h + kLengthAt);
    if (length > max_payload_) {
      const auto type = static_cast<MessageType>(le16(h + kTypeAt));
      throw_malformed(consumed_ + kLengthAt,
                      std::string(type_name(type)) + " payload length " + std::to_string(length),
                      "at most " + std::to_string(max_payload_) + " bytes");
    }
  }
  if (have >= kHeaderSize) {
    const double t = std::bit_cast<double>(le64(h + kTimeAt));
    if (!std::isfinite(t)) {
      throw_malformed(consumed_ + kTimeAt, "a non-finite simulation time", "a finite time in s");
    }
  }
}

std::optional<MessageType> FrameDecoder::next_type() {
  if (buffered() == 0) return std::nullopt;
  check_header_prefix();
  if (buffered() < kHeaderSize) return std::nullopt;
  const std::uint8_t* h = buf_.data() + start_;
  const std::uint32_t length = le32(h + kLengthAt);
  if (buffered() < kHeaderSize + length) return std::nullopt;

  const auto type = static_cast<MessageType>(le16(h + kTypeAt));
  const std::uint64_t seq = le64(h + kSeqAt);
  // Fields a type does not use must be zero, so every frame has one meaning and one
  // encoding, and garbage that happens to pass the header checks is still caught.
  const bool timed = type == MessageType::State || type == MessageType::Probe;
  const bool sequenced = timed || type == MessageType::Bye || type == MessageType::Error;
  if (!sequenced && seq != 0) {
    throw_malformed(consumed_ + kSeqAt, std::string(type_name(type)) + " with sequence number " + std::to_string(seq),
                    "0");
  }
  if (!timed && le64(h + kTimeAt) != 0) {
    throw_malformed(consumed_ + kTimeAt,
                    std::string(type_name(type)) + " with a time field of " +
                        std::to_string(std::bit_cast<double>(le64(h + kTimeAt))),
                    "0 (only STATE and PROBE carry a time)");
  }
  return type;
}

template <class Parse>
void FrameDecoder::parse_payload(Parse parse) {
  const std::uint8_t* h = buf_.data() + start_;
  const std::uint32_t length = le32(h + kLengthAt);
  const auto type = static_cast<MessageType>(le16(h + kTypeAt));
  WireReader r({h + kHeaderSize, length}, consumed_ + kHeaderSize, type_name(type));
  parse(r, type, le16(h + kVersionAt), le64(h + kSeqAt), std::bit_cast<double>(le64(h + kTimeAt)));
  r.expect_end();
  start_ += kHeaderSize + length;
  consumed_ += kHeaderSize + length;
}

std::optional<Message> FrameDecoder::next() {
  if (!next_type()) return std::nullopt;
  Message m;
  parse_payload([&](WireReader& r, MessageType type, std::uint16_t version, std::uint64_t seq, double t) {
    switch (type) {
      case MessageType::Hello: m = read_hello(r, version); break;
      case MessageType::Welcome: m = read_welcome(r, version); break;
      case MessageType::Reject: m = Reject{r.str("reason")}; break;
      case MessageType::State: {
        State s;
        read_state(r, seq, t, s);
        m = std::move(s);
        break;
      }
      case MessageType::Probe: {
        ProbeReply p;
        read_probe(r, version, seq, t, p);
        m = std::move(p);
        break;
      }
      case MessageType::Bye: m = Bye{seq}; break;
      case MessageType::Error: m = ErrorReport{seq, r.str("text")}; break;
    }
  });
  return m;
}

bool FrameDecoder::next_into(State& into) {
  if (next_type() != MessageType::State) return false;
  parse_payload(
      [&](WireReader& r, MessageType, std::uint16_t, std::uint64_t seq, double t) { read_state(r, seq, t, into); });
  return true;
}

bool FrameDecoder::next_into(ProbeReply& into) {
  if (next_type() != MessageType::Probe) return false;
  parse_payload([&](WireReader& r, MessageType, std::uint16_t version, std::uint64_t seq, double t) {
    read_probe(r, version, seq, t, into);
  });
  return true;
}

std::string FrameDecoder::partial_description() const {
  const std::size_t have = buffered();
  if (have < kHeaderSize) {
    return std::to_string(have) + " of the " + std::to_string(kHeaderSize) + " header bytes";
  }
  const std::uint8_t* h = buf_.data() + start_;
  const auto type = static_cast<MessageType>(le16(h + kTypeAt));
  return std::to_string(have) + " of the " + std::to_string(kHeaderSize + le32(h + kLengthAt)) +
         " bytes of a " + std::string(type_name(type)) + " frame";
}

Message decode_frame(std::span<const std::uint8_t> bytes) {
  FrameDecoder d;
  d.feed(bytes);
  auto m = d.next();
  if (!m) {
    throw_malformed(bytes.size(), "end of input after " + d.partial_description(),
                    "a complete frame");
  }
  if (d.buffered() != 0) {
    throw_malformed(d.offset(), std::to_string(d.buffered()) + " bytes after the frame",
                    "exactly one frame");
  }
  return std::move(*m);
}

}  // namespace bondsim::ipc
