#pragma once
// The serving process's hold on a pipe name: the private directory, the flock'ed lock
// file, and the FIFO pair it creates; all removed again when the claim ends.
//
// Stale pairs: a server that crashed leaves its FIFOs behind but not its flock (the
// kernel drops it with the process), so "the lock is free" means "nobody serves this
// name" and leftover FIFOs of ours are replaced (with a note saying so).  Anything else
// at those paths (a regular file, a symlink, another user's FIFO) is refused, never
// deleted.

#include <memory>
#include <string>
#include <vector>

#include "ipc/fifo/fifo_dir.h"

namespace bondsim::ipc {

class FifoCleanup;

class FifoClaim {
 public:
  // Throws Error(Setup) with the reason if the name cannot be served.
  FifoClaim(const std::string& name, const std::string& dir, bool cleanup_on_signal);
  ~FifoClaim();
  FifoClaim(const FifoClaim&) = delete;
  FifoClaim& operator=(const FifoClaim&) = delete;

  const FifoPaths& paths() const { return paths_; }
  const std::string& name() const { return name_; }
  // Things worth telling the user, e.g. that a stale pair was replaced.
  const std::vector<std::string>& notes() const { return notes_; }
  // True if `fd` is the FIFO this claim created at `path` (not something put there since).
  bool is_ours(int fd, const std::string& path) const;
  // Puts a fresh FIFO pair at the paths (atomically, by rename) once a client has
  // opened the current one: each session has pipes of its own, so a client that comes
  // while the last session is still closing cannot open its pipes, and waits (ENXIO)
  // until the server opens the new pair.
  void renew_fifos();

 private:
  void take_lock();
  void clear_stale();
  void create_fifos();
  void make_fifo(const std::string& path, unsigned long long& ino);

  std::string next_c2s() const { return paths_.c2s + ".next"; }
  std::string next_s2c() const { return paths_.s2c + ".next"; }

  std::string name_;
  FifoPaths paths_;
  int lock_fd_ = -1;
  unsigned long long c2s_ino_ = 0, s2c_ino_ = 0, dev_ = 0;
  std::unique_ptr<FifoCleanup> cleanup_;
  std::vector<std::string> notes_;
};

}  // namespace bondsim::ipc
