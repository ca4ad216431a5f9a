#pragma once
// The co-simulation protocol's messages as plain values.  protocol/ turns them into
// bytes and back without any I/O (encode.h, decode.h); the transports (fifo/, tcp/)
// only move bytes.  The byte layout is specified in docs/protocol.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace bondsim::ipc {

// Every frame starts with these four bytes ("BSIM").
inline constexpr std::array<std::uint8_t, 4> kMagic{0x42, 0x53, 0x49, 0x4D};
// The header's version is that of the frame's layout: 1 for every frame of a session
// without contacts (and for STATE, REJECT, BYE, ERROR always); 2 for the HELLO, WELCOME
// and PROBE frames of a session whose client asked for contact pairs.  A version-1 peer
// therefore sees exactly the frames it always did.
inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::uint16_t kContactsVersion = 2;
inline constexpr std::uint16_t kLatestVersion = kContactsVersion;
// Contact points of one pair in one PROBE: at least the nearest points (1), at most a
// manifold of this many.  The bound keeps a garbage count from costing anything.
inline constexpr std::uint32_t kMaxContactPoints = 16;
// distance, on_a xyz, on_b xyz, normal xyz: ten f64.
inline constexpr std::size_t kContactPointBytes = 80;
// magic(4) version(2) type(2) length(4) sequence(8) time(8)
inline constexpr std::size_t kHeaderSize = 28;
// Upper bound of a payload, checked before anything is allocated for it.  The largest
// legitimate message (a HELLO naming a few hundred signals) is a few KiB.
inline constexpr std::uint32_t kMaxPayload = 1u << 20;
// Strings carry a u16 byte count.
inline constexpr std::size_t kMaxStringBytes = 0xFFFF;

enum class MessageType : std::uint16_t {
  Hello = 1,    // client -> server: the signals it sends, the probes it wants, token
  Welcome = 2,  // server -> client: joint units (one per joint), probe names
  Reject = 3,   // server -> client: handshake refused, with the reason
  State = 4,    // client -> server: joint values at time t
  Probe = 5,    // server -> client: each probe's x y z (mm) for the STATE of the same seq
  Bye = 6,      // either way: orderly end of the session
  Error = 7,    // either way: the sender gives up, with the reason
};
inline constexpr std::uint16_t kFirstType = 1;
inline constexpr std::uint16_t kLastType = 7;

std::string_view type_name(MessageType type);  // "HELLO", "STATE", ...

// A signal the client sends; the unit is checked against the server's joint.
struct Signal {
  std::string name;  // e.g. "q1_rad"
  std::string unit;  // e.g. "rad" (revolute joint) or "mm" (prismatic joint)
  bool operator==(const Signal&) const = default;
};

struct Hello {
  std::vector<Signal> signals;      // one per joint, in joint order
  std::vector<std::string> probes;  // probes the client needs; the server must have them all
  std::string token;                // shared secret; empty when the server needs none
  std::string software;             // free text for messages, e.g. "bondsim 0.1.0"
  // Contact pairs (the scene's Contact statements) whose points every PROBE is to carry,
  // in this order.  Non-empty makes it a version-2 HELLO.
  std::vector<std::string> contacts{};
  bool operator==(const Hello&) const = default;
};

struct Welcome {
  std::vector<std::string> joint_units;  // the joint count is its size
  std::vector<std::string> probes;       // every PROBE lists points in this order
  std::string software;                  // e.g. "bondsim-visual 0.1.0 (abb_irb1600_12.scn)"
  // The contact pairs granted: exactly the HELLO's, in its order (version 2 when non-empty).
  std::vector<std::string> contacts{};
  bool operator==(const Welcome&) const = default;
};

struct Reject {
  std::string reason;
  bool operator==(const Reject&) const = default;
};

struct State {
  std::uint64_t seq = 0;       // strictly increasing within a session, first is 1
  double t = 0.0;              // simulation time, s
  std::vector<double> values;  // one per joint, in the units named in HELLO
  bool operator==(const State&) const = default;
};

struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;  // mm
  bool operator==(const Point3&) const = default;
};

// One contact point of a pair, in the scene's root frame and units (mm).  Plain data:
// the protocol knows nothing of how the scene computes it.
struct ContactPoint {
  double distance = 0.0;  // signed; < 0 when the bodies penetrate
  Point3 on_a;            // witness point on body A
  Point3 on_b;            // witness point on body B
  Point3 normal;          // unit, from A towards B
  bool operator==(const ContactPoint&) const = default;
};
// The points of one pair: 1 (the nearest points) to kMaxContactPoints (a manifold).
using PairContacts = std::vector<ContactPoint>;

// The answer to one STATE: same seq and t, one point per probe of the WELCOME, then
// the contacts of each pair of the WELCOME, in its order (none in a version-1 session).
struct ProbeReply {
  std::uint64_t seq = 0;
  double t = 0.0;
  std::vector<Point3> points;
  std::vector<PairContacts> contacts{};
  bool operator==(const ProbeReply&) const = default;
};

struct Bye {
  std::uint64_t seq = 0;  // the last sequence number sent (client) or answered (server)
  bool operator==(const Bye&) const = default;
};

struct ErrorReport {
  std::uint64_t seq = 0;  // the sequence number it concerns, 0 if none
  std::string text;
  bool operator==(const ErrorReport&) const = default;
};

using Message = std::variant<Hello, Welcome, Reject, State, ProbeReply, Bye, ErrorReport>;

MessageType type_of(const Message& message);

}  // namespace bondsim::ipc
