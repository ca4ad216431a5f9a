#include "ipc/protocol/encode.h"

#include <cmath>
#include <string>

#include "ipc/protocol/error.h"
#include "ipc/protocol/wire.h"

namespace bondsim::ipc {

namespace {

std::uint32_t count_of(std::size_t n, const char* what) {
  if (n > 0xFFFFFFFFu) throw Error(Error::Kind::Usage, std::string("too many ") + what);
  return static_cast<std::uint32_t>(n);
}

struct PayloadWriter {
  WireWriter& w;

  void operator()(const Hello& m) const {
    w.u32(count_of(m.signals.size(), "signals"));
    for (const auto& s : m.signals) {
      w.str(s.name, "HELLO signal name");
      w.str(s.unit, "HELLO signal unit");
    }
    w.u32(count_of(m.probes.size(), "probes"));
    for (const auto& p : m.probes) w.str(p, "HELLO probe name");
    w.str(m.token, "HELLO token");
    w.str(m.software, "HELLO software");
  }
  void operator()(const Welcome& m) const {
    w.u32(count_of(m.joint_units.size(), "joints"));
    for (const auto& u : m.joint_units) w.str(u, "WELCOME joint unit");
    w.u32(count_of(m.probes.size(), "probes"));
    for (const auto& p : m.probes) w.str(p, "WELCOME probe name");
    w.str(m.software, "WELCOME software");
  }
  void operator()(const Reject& m) const { w.str(m.reason, "REJECT reason"); }
  void operator()(const State& m) const {
    w.u32(count_of(m.values.size(), "values"));
    for (double v : m.values) w.f64(v);
  }
  void operator()(const ProbeReply& m) const {
    w.u32(count_of(m.points.size(), "points"));
    for (const auto& p : m.points) {
      w.f64(p.x);
      w.f64(p.y);
      w.f64(p.z);
    }
  }
  void operator()(const Bye&) const {}
  void operator()(const ErrorReport& m) const { w.str(m.text, "ERROR text"); }
};

std::uint64_t seq_of(const Message& m) {
  if (auto* s = std::get_if<State>(&m)) return s->seq;
  if (auto* p = std::get_if<ProbeReply>(&m)) return p->seq;
  if (auto* b = std::get_if<Bye>(&m)) return b->seq;
  if (auto* e = std::get_if<ErrorReport>(&m)) return e->seq;
  return 0;
}

double time_of(const Message& m) {
  if (auto* s = std::get_if<State>(&m)) return s->t;
  if (auto* p = std::get_if<ProbeReply>(&m)) return p->t;
  return 0.0;
}

}  // namespace

void encode(const Message& message, std::vector<std::uint8_t>& out) {
  const double t = time_of(message);
  if (!std::isfinite(t)) {
    throw Error(Error::Kind::Usage, std::string(type_name(type_of(message))) +
                                        " time is not finite, expected a finite simulation time");
  }
  const std::size_t start = out.size();
  WireWriter w(out);
  w.reserve(kHeaderSize + 64);  // a PROBE of two probes, a short ERROR: no reallocation
  w.bytes(kMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(type_of(message)));
  const std::size_t length_at = w.size();
  w.u32(0);  // patched below, once the payload size is known
  w.u64(seq_of(message));
  w.f64(t);
  try {
    std::visit(PayloadWriter{w}, message);
  } catch (...) {
    out.resize(start);  // leave the caller's buffer as it was
    throw;
  }
  const std::size_t payload = out.size() - start - kHeaderSize;
  if (payload > kMaxPayload) {
    out.resize(start);
    throw Error(Error::Kind::Usage, std::string(type_name(type_of(message))) + " payload of " +
                                        std::to_string(payload) + " bytes, expected at most " +
                                        std::to_string(kMaxPayload));
  }
  w.patch_u32(length_at, static_cast<std::uint32_t>(payload));
}

namespace {
// The header and count of a STATE or PROBE frame, with room reserved for the rest.
void timed_header(WireWriter& w, MessageType type, std::uint64_t seq, double t, std::size_t count,
                  std::size_t element_bytes) {
  if (!std::isfinite(t)) {
    throw Error(Error::Kind::Usage, std::string(type_name(type)) + " time is not finite, expected a finite simulation time");
  }
  const std::size_t payload = 4 + element_bytes * count;
  if (payload > kMaxPayload) {
    throw Error(Error::Kind::Usage, std::string(type_name(type)) + " payload of " + std::to_string(payload) +
                                        " bytes, expected at most " + std::to_string(kMaxPayload));
  }
  w.reserve(kHeaderSize + payload);
  w.bytes(kMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(type));
  w.u32(static_cast<std::uint32_t>(payload));
  w.u64(seq);
  w.f64(t);
  w.u32(static_cast<std::uint32_t>(count));
}
}  // namespace

void encode_state(std::uint64_t seq, double t, std::span<const double> values, std::vector<std::uint8_t>& out) {
  WireWriter w(out);
  timed_header(w, MessageType::State, seq, t, values.size(), 8);
  for (double v : values) w.f64(v);
}

void encode_probe(std::uint64_t seq, double t, std::span<const Point3> points, std::vector<std::uint8_t>& out) {
  WireWriter w(out);
  timed_header(w, MessageType::Probe, seq, t, points.size(), 24);
  for (const auto& p : points) {
    w.f64(p.x);
    w.f64(p.y);
    w.f64(p.z);
  }
}

std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> out;
  encode(message, out);
  return out;
}

}  // namespace bondsim::ipc
