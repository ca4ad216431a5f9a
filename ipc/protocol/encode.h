#pragma once
// Message -> bytes of one frame (docs/protocol.md).  Pure: no I/O, no global state.

#include <cstdint>
#include <vector>

#include "ipc/protocol/messages.h"

namespace bondsim::ipc {

// Appends one complete frame to `out` (so a caller can reuse one buffer and send the
// frame in a single write).  Throws Error(Usage) for what the format cannot carry:
// a string over 65535 bytes or not UTF-8, a payload over kMaxPayload, a non-finite time.
void encode(const Message& message, std::vector<std::uint8_t>& out);

std::vector<std::uint8_t> encode(const Message& message);

}  // namespace bondsim::ipc
