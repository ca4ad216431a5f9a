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

// Checks a reply's contacts against what the format can carry; throws Error(Usage).
void check_pair_sizes(const std::vector<PairContacts>& contacts) {
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::size_t n = contacts[i].size();
    if (n < 1 || n > kMaxContactPoints) {
      throw Error(Error::Kind::Usage, "PROBE contact pair " + std::to_string(i + 1) + " with " + std::to_string(n) +
                                          " points, expected 1 to " + std::to_string(kMaxContactPoints));
    }
  }
}

void write_point(WireWriter& w, const Point3& p) {
  w.f64(p.x);
  w.f64(p.y);
  w.f64(p.z);
}

// After the probe points of a version-2 PROBE: pair count, then per pair its points.
void write_contacts(WireWriter& w, const std::vector<PairContacts>& contacts) {
  w.u32(static_cast<std::uint32_t>(contacts.size()));
  for (const PairContacts& pair : contacts) {
    w.u32(static_cast<std::uint32_t>(pair.size()));
    for (const ContactPoint& c : pair) {
      w.f64(c.distance);
      write_point(w, c.on_a);
      write_point(w, c.on_b);
      write_point(w, c.normal);
    }
  }
}

// Bytes of write_contacts() for these pairs.
std::size_t contacts_bytes(const std::vector<PairContacts>& contacts) {
  std::size_t n = 4;
  for (const PairContacts& pair : contacts) n += 4 + kContactPointBytes * pair.size();
  return n;
}

void write_names(WireWriter& w, const std::vector<std::string>& names, const char* what, std::string_view field) {
  w.u32(count_of(names.size(), what));
  for (const auto& n : names) w.str(n, field);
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
    if (!m.contacts.empty()) write_names(w, m.contacts, "contact pairs", "HELLO contact pair name");
  }
  void operator()(const Welcome& m) const {
    w.u32(count_of(m.joint_units.size(), "joints"));
    for (const auto& u : m.joint_units) w.str(u, "WELCOME joint unit");
    w.u32(count_of(m.probes.size(), "probes"));
    for (const auto& p : m.probes) w.str(p, "WELCOME probe name");
    w.str(m.software, "WELCOME software");
    if (!m.contacts.empty()) write_names(w, m.contacts, "contact pairs", "WELCOME contact pair name");
  }
  void operator()(const Reject& m) const { w.str(m.reason, "REJECT reason"); }
  void operator()(const State& m) const {
    w.u32(count_of(m.values.size(), "values"));
    for (double v : m.values) w.f64(v);
  }
  void operator()(const ProbeReply& m) const {
    w.u32(count_of(m.points.size(), "points"));
    for (const auto& p : m.points) write_point(w, p);
    if (!m.contacts.empty()) write_contacts(w, m.contacts);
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

// The frame layout's version (messages.h): 2 only where contact pairs are carried.
std::uint16_t version_of(const Message& m) {
  if (auto* h = std::get_if<Hello>(&m)) return h->contacts.empty() ? kProtocolVersion : kContactsVersion;
  if (auto* w = std::get_if<Welcome>(&m)) return w->contacts.empty() ? kProtocolVersion : kContactsVersion;
  if (auto* p = std::get_if<ProbeReply>(&m)) return p->contacts.empty() ? kProtocolVersion : kContactsVersion;
  return kProtocolVersion;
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
  if (auto* p = std::get_if<ProbeReply>(&message)) check_pair_sizes(p->contacts);
  const std::size_t start = out.size();
  WireWriter w(out);
  w.reserve(kHeaderSize + 64);  // a PROBE of two probes, a short ERROR: no reallocation
  w.bytes(kMagic);
  w.u16(version_of(message));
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
                  std::size_t element_bytes, std::size_t extra_bytes = 0) {
  if (!std::isfinite(t)) {
    throw Error(Error::Kind::Usage, std::string(type_name(type)) + " time is not finite, expected a finite simulation time");
  }
  const std::size_t payload = 4 + element_bytes * count + extra_bytes;
  if (payload > kMaxPayload) {
    throw Error(Error::Kind::Usage, std::string(type_name(type)) + " payload of " + std::to_string(payload) +
                                        " bytes, expected at most " + std::to_string(kMaxPayload));
  }
  w.reserve(kHeaderSize + payload);
  w.bytes(kMagic);
  w.u16(extra_bytes == 0 ? kProtocolVersion : kContactsVersion);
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
  for (const auto& p : points) write_point(w, p);
}

void encode_probe(std::uint64_t seq, double t, std::span<const Point3> points,
                  const std::vector<PairContacts>& contacts, std::vector<std::uint8_t>& out) {
  if (contacts.empty()) {
    encode_probe(seq, t, points, out);
    return;
  }
  check_pair_sizes(contacts);
  WireWriter w(out);
  timed_header(w, MessageType::Probe, seq, t, points.size(), 24, contacts_bytes(contacts));
  for (const auto& p : points) write_point(w, p);
  write_contacts(w, contacts);
}

std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> out;
  encode(message, out);
  return out;
}

}  // namespace bondsim::ipc
