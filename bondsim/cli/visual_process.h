#pragma once
// `bondsim run --with-visual SCRIPT`: the visualizer as a separate process that this
// run starts (posix_spawn), talks to over named pipes, and stops.  The child gets a
// process group of its own, so a Ctrl-C in the terminal reaches only the dynamics, which
// then ends the session cleanly (BYE: the visualizer finishes its frames and exits 0).
// Its stderr is ours; its stdout (one "ready" line) goes to our stderr too.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::cli {

// Where bondsim-visual is: $BONDSIM_VISUAL if set; else beside this executable, or in
// the build tree's visual/cli/ (this executable being bondsim/cli/bondsim); else on
// PATH.  Throws std::runtime_error listing the places looked at.
std::string find_visual_executable();

// A pipe name of our own for this run: "bondsim-PID-N".
std::string unique_pipe_name();

// After our visualizer died without cleaning up (SIGKILL): removes the FIFO pair and
// lock files it left for `pipe` (only FIFOs and regular files of ours, and only if no
// process holds the name's lock).  Returns whether anything was removed.
bool remove_dead_server_pipe(const std::string& pipe);

class VisualProcess {
 public:
  // Starts `exe` with `args` (argv[1..]).  Throws std::runtime_error if it cannot.
  VisualProcess(const std::string& exe, const std::vector<std::string>& args);
  // Still running: SIGTERM, up to 2 s, then SIGKILL; always reaped.
  ~VisualProcess();
  void stop();  // the same, now
  VisualProcess(const VisualProcess&) = delete;
  VisualProcess& operator=(const VisualProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();  // false once it has exited (the status is kept)
  // Waits up to `timeout` for it to exit; its wait status, or nullopt if still running.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  // "exited with status 0", "was killed by SIGKILL", ...
  static std::string describe(int wait_status);
  std::optional<int> status() const { return status_; }

 private:
  void reap(int options);
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace bondsim::cli
