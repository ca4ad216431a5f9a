#pragma once
// Time limits of the IPC calls: every wait has a deadline on the steady clock.

#include <chrono>
#include <string>

namespace bondsim::ipc {

using Clock = std::chrono::steady_clock;
using Deadline = Clock::time_point;
inline constexpr Deadline kNoDeadline = Deadline::max();

// now + d, or kNoDeadline for a zero or negative duration ("wait forever").
inline Deadline deadline_after(std::chrono::milliseconds d) {
  return d.count() <= 0 ? kNoDeadline : Clock::now() + d;
}

// "2.5 s", for messages.
std::string seconds_text(std::chrono::milliseconds d);

}  // namespace bondsim::ipc
