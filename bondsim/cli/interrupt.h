#pragma once
// SIGINT/SIGTERM during a run: the handler only records the signal; the solver polls it
// (SolverOptions::stop_request), stops at a clean point, the sinks flush their complete
// rows, and the program exits non-zero with a message.  A second signal kills as usual.

#include <atomic>

namespace bondsim::cli {

// The recorded signal number, 0 while none arrived.
const std::atomic<int>& stop_signal();
void install_stop_handlers();
const char* signal_name(int sig);

}  // namespace bondsim::cli
