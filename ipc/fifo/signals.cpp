#include "ipc/fifo/signals.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace bondsim::ipc {

namespace {

// Fixed storage: the handler may not allocate or lock.
constexpr int kSlots = 16;
constexpr int kPathsPerSlot = 6;
constexpr std::size_t kPathMax = 512;

struct Slot {
  std::atomic<int> used{0};
  char paths[kPathsPerSlot][kPathMax];
};
Slot g_slots[kSlots];
std::mutex g_slots_mutex;  // serialises registration; the handler does not take it
static_assert(std::atomic<int>::is_always_lock_free);

// errno is kept for the code the signal interrupted: the handler returns before the
// re-raised signal (blocked while it runs) ends the process, and unlink() of a path
// already gone sets it (ThreadSanitizer reports a handler that changes it).
extern "C" void unlink_and_die(int sig) {
  const int saved_errno = errno;
  for (auto& slot : g_slots) {
    if (slot.used.load(std::memory_order_acquire) == 0) continue;
    for (auto& p : slot.paths) {
      if (p[0] != '\0') ::unlink(p);
    }
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
  errno = saved_errno;
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0) continue;
      if ((old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = unlink_and_die;
      ::sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

}  // namespace

void ignore_sigpipe() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction old {};
    if (::sigaction(SIGPIPE, nullptr, &old) == 0 && (old.sa_flags & SA_SIGINFO) == 0 &&
        old.sa_handler == SIG_DFL) {
      ::signal(SIGPIPE, SIG_IGN);
    }
  });
}

FifoCleanup::FifoCleanup(const std::vector<std::string>& paths) {
  if (paths.size() > static_cast<std::size_t>(kPathsPerSlot)) return;
  for (const auto& p : paths) {
    if (p.size() >= kPathMax) return;
  }
  install_handlers_once();
  std::lock_guard lock(g_slots_mutex);
  for (int i = 0; i < kSlots; ++i) {
    Slot& s = g_slots[i];
    if (s.used.load() != 0) continue;
    for (auto& p : s.paths) p[0] = '\0';
    for (std::size_t k = 0; k < paths.size(); ++k) {
      std::memcpy(s.paths[k], paths[k].c_str(), paths[k].size() + 1);
    }
    s.used.store(1, std::memory_order_release);
    slot_ = i;
    return;
  }
}

FifoCleanup::~FifoCleanup() {
  if (slot_ < 0) return;
  std::lock_guard lock(g_slots_mutex);
  g_slots[slot_].used.store(0, std::memory_order_release);
}

}  // namespace bondsim::ipc
