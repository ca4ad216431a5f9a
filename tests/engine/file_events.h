#pragma once
// Waiting for a file to reach a state without sleeping: inotify on its folder wakes the
// waiter at every creation, write or rename there, and the state is checked again.

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>

#include "tests/engine/process.h"

namespace bondsim::test {

// Calls done(the file's text, empty while it does not exist) now and after every change
// in the file's folder until it returns true.  False if `limit` passes first: a guard
// against a hang, far above any wait a passing test has (not a timing assertion).
inline bool wait_for_file(const std::filesystem::path& file, const std::function<bool(const std::string&)>& done,
                          std::chrono::seconds limit = std::chrono::seconds(120)) {
  const int fd = ::inotify_init1(IN_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), "inotify_init1");
  const std::string dir = file.has_parent_path() ? file.parent_path().string() : std::string(".");
  if (::inotify_add_watch(fd, dir.c_str(), IN_CREATE | IN_MODIFY | IN_MOVED_TO | IN_CLOSE_WRITE) < 0) {
    const int e = errno;
    ::close(fd);
    throw std::system_error(e, std::generic_category(), "inotify_add_watch " + dir);
  }
  const auto deadline = std::chrono::steady_clock::now() + limit;
  bool reached = false;
  // The first check comes after the watch is set, so no change between them is missed.
  while (!(reached = done(slurp(file)))) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) > 0) {
      char events[4096];  // which change it was does not matter: the state is read again
      (void)!::read(fd, events, sizeof events);
    }
  }
  ::close(fd);
  return reached;
}

}  // namespace bondsim::test
