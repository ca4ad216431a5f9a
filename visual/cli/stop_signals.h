#pragma once
// SIGINT, SIGTERM and SIGHUP to `bondsim-visual serve`: the server stops as the protocol
// says (BYE to a client being served, its frames finished, the FIFOs removed, exit 0 or
// 1 by the last session), instead of the signal's default death.
//
// Construct it before any thread starts: it blocks the three signals in the calling
// thread, so every thread created afterwards inherits the mask, and a thread of its own
// takes them from a signalfd and calls `on_signal` once.  A second signal then gets the
// disposition in force (the FIFO cleanup of fifo/signals.h, else the default death).

#include <signal.h>

#include <atomic>
#include <functional>
#include <thread>

namespace bondsim::visual::cli {

class StopOnSignals {
 public:
  explicit StopOnSignals(std::function<void(int sig)> on_signal);
  ~StopOnSignals();  // ends its thread; restores the caller's signal mask
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  int received() const { return received_.load(); }  // the first signal's number, 0 while none

 private:
  void watch();

  std::function<void(int)> on_signal_;
  sigset_t set_{};
  sigset_t old_mask_{};
  int signal_fd_ = -1;
  int done_fd_ = -1;  // eventfd: readable when the destructor asks the thread to end
  std::atomic<int> received_{0};
  std::thread thread_;
};

const char* signal_name(int sig);  // "SIGINT", "SIGTERM", "SIGHUP", else "a signal"

}  // namespace bondsim::visual::cli
