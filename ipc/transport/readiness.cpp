#include "ipc/transport/readiness.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <ctime>
#include <stdexcept>

namespace bondsim::ipc {

Ready wait_ready(std::span<pollfd> fds, Deadline deadline, int stop_fd) {
  pollfd all[4];
  if (fds.size() > 3) throw std::logic_error("wait_ready: at most 3 descriptors");
  nfds_t n = 0;
  for (const pollfd& f : fds) all[n++] = {f.fd, f.events, 0};
  const nfds_t stop_at = n;
  if (stop_fd >= 0) all[n++] = {stop_fd, POLLIN, 0};
  while (true) {
    timespec ts{};
    timespec* timeout = nullptr;
    if (deadline != kNoDeadline) {
      // A deadline already past still gets one look (a zero timeout): what arrived while
      // this thread was not running (a loaded machine) is not hidden by the deadline.
      const auto left = std::max<std::int64_t>(
          0, std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()).count());
      ts.tv_sec = static_cast<time_t>(left / 1'000'000'000);
      ts.tv_nsec = static_cast<long>(left % 1'000'000'000);
      timeout = &ts;
    }
    const int r = ::ppoll(all, n, timeout, nullptr);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("ppoll failed");
    }
    if (r == 0) return Ready::TimedOut;
    if (stop_fd >= 0 && all[stop_at].revents != 0) return Ready::Stopped;
    for (nfds_t i = 0; i < stop_at; ++i) fds[i].revents = all[i].revents;
    return Ready::Some;
  }
}

}  // namespace bondsim::ipc
