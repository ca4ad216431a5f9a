#pragma once
// Process-wide signal concerns of the pipe transport.
//  - SIGPIPE: writing to a FIFO whose reader died raises it, and its default action kills
//    the process; we ignore it and treat EPIPE as "peer lost".
//  - SIGINT / SIGTERM / SIGHUP: their default action would leave the FIFOs behind, so
//    while a FifoCleanup is alive a handler unlinks its paths and then dies of the same
//    signal.  It is installed only for signals still at their default disposition: a
//    program with its own handler keeps it (and cleans up by destroying its Server).

#include <string>
#include <vector>

namespace bondsim::ipc {

// Sets SIGPIPE to ignored unless the program chose a disposition already.
void ignore_sigpipe();

class FifoCleanup {
 public:
  explicit FifoCleanup(const std::vector<std::string>& paths);
  ~FifoCleanup();
  FifoCleanup(const FifoCleanup&) = delete;
  FifoCleanup& operator=(const FifoCleanup&) = delete;

 private:
  int slot_ = -1;  // -1: not registered (all slots taken or a path too long)
};

}  // namespace bondsim::ipc
