#pragma once
// Internal: waiting for descriptors to become ready under a deadline, on the hot path of
// every exchange.  One ppoll() on the native handles (plus the reactor's stop eventfd)
// and then one read() or write() through the Asio object: the same two system calls a
// bare blocking read() needs plus one, where Asio's async path (speculative read,
// epoll_wait, read, and a zero-timeout epoll_wait after each completion) costs three
// more per side and round trip (measured by bench/ipc; see docs/protocol.md).
// Level-triggered, so no readiness edge can be missed between calls.

#include <poll.h>

#include <span>

#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

enum class Ready { Some, TimedOut, Stopped };

// Waits until an entry of `fds` has revents, the deadline passes, or `stop_fd` (an
// eventfd, or -1) becomes readable.  Retries on EINTR.  At most 3 entries.
Ready wait_ready(std::span<pollfd> fds, Deadline deadline, int stop_fd);

}  // namespace bondsim::ipc
