#include "visual/cli/stop_signals.h"

#include <poll.h>
#include <pthread.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace bondsim::visual::cli {

StopOnSignals::StopOnSignals(std::function<void(int sig)> on_signal) : on_signal_(std::move(on_signal)) {
  ::sigemptyset(&set_);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaddset(&set_, sig);
  if (const int rc = ::pthread_sigmask(SIG_BLOCK, &set_, &old_mask_); rc != 0)
    throw std::runtime_error(std::string("cannot block SIGINT/SIGTERM/SIGHUP: ") + std::strerror(rc));
  signal_fd_ = ::signalfd(-1, &set_, SFD_CLOEXEC);
  done_fd_ = ::eventfd(0, EFD_CLOEXEC);
  if (signal_fd_ < 0 || done_fd_ < 0) {
    const int e = errno;
    if (signal_fd_ >= 0) ::close(signal_fd_);
    if (done_fd_ >= 0) ::close(done_fd_);
    ::pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    throw std::runtime_error(std::string("cannot watch SIGINT/SIGTERM/SIGHUP: ") + std::strerror(e));
  }
  thread_ = std::thread([this] { watch(); });
}

StopOnSignals::~StopOnSignals() {
  const std::uint64_t one = 1;
  if (::write(done_fd_, &one, sizeof one) < 0) {
    // Cannot fail on a fresh eventfd counter; the thread would still end with the process.
  }
  thread_.join();
  ::close(signal_fd_);
  ::close(done_fd_);
  ::pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

void StopOnSignals::watch() {
  pollfd fds[2] = {{done_fd_, POLLIN, 0}, {signal_fd_, POLLIN, 0}};
  nfds_t watched = 2;
  while (true) {
    if (::poll(fds, watched, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (fds[0].revents != 0) return;
    if (watched == 2 && fds[1].revents != 0) {
      signalfd_siginfo info{};
      if (::read(signal_fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) continue;
      received_.store(static_cast<int>(info.ssi_signo));
      on_signal_(static_cast<int>(info.ssi_signo));
      // From now on a signal is delivered to this thread with the disposition in force.
      watched = 1;
      ::pthread_sigmask(SIG_UNBLOCK, &set_, nullptr);
    }
  }
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

}  // namespace bondsim::visual::cli
