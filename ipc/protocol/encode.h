#pragma once
// Message -> bytes of one frame (docs/protocol.md).  Pure: no I/O, no global state.

#include <cstdint>
#include <span>
#include <vector>

#include "ipc/protocol/messages.h"

namespace bondsim::ipc {

// Appends one complete frame to `out` (so a caller can reuse one buffer and send the
// frame in a single write).  Throws Error(Usage) for what the format cannot carry:
// a string over 65535 bytes or not UTF-8, a payload over kMaxPayload, a non-finite time,
// a PROBE contact pair with no points or more than kMaxContactPoints.
void encode(const Message& message, std::vector<std::uint8_t>& out);

std::vector<std::uint8_t> encode(const Message& message);

// The same bytes as encode(State{seq, t, values}), without building the State: the
// client's hot path sends the caller's values as they are.
void encode_state(std::uint64_t seq, double t, std::span<const double> values, std::vector<std::uint8_t>& out);

// Likewise encode(ProbeReply{seq, t, points}), for the server's hot path.
void encode_probe(std::uint64_t seq, double t, std::span<const Point3> points, std::vector<std::uint8_t>& out);
// encode(ProbeReply{seq, t, points, contacts}): version 2 when `contacts` is non-empty.
// Throws Error(Usage) for a pair with no points or more than kMaxContactPoints.
void encode_probe(std::uint64_t seq, double t, std::span<const Point3> points,
                  const std::vector<PairContacts>& contacts, std::vector<std::uint8_t>& out);

}  // namespace bondsim::ipc
