#pragma once
// Where a pipe name's FIFOs live, and the checks that keep them private: a directory of
// our own with mode 0700, FIFOs 0600.  Plain POSIX, no Boost.Asio.
//
//   DIR/NAME.c2s     client -> server FIFO
//   DIR/NAME.s2c     server -> client FIFO
//   DIR/NAME.lock    flock'ed by the serving process for as long as it serves (holds its pid)
//   DIR/NAME.client  flock'ed by the connected client: one client at a time
//   DIR/NAME.{c2s,s2c}.next  for a moment while the server renews the pair (fifo_claim.h)
// DIR is $XDG_RUNTIME_DIR/bondsim, or ${TMPDIR:-/tmp}/bondsim-UID without it.

#include <string>

namespace bondsim::ipc {

struct FifoPaths {
  std::string dir, c2s, s2c, lock, client_lock;
};

std::string default_fifo_dir();

// Throws Error(Setup) unless the name is 1..64 of [A-Za-z0-9._-], not starting with '.'.
void validate_pipe_name(const std::string& name);

// `dir` empty means default_fifo_dir().
FifoPaths fifo_paths(const std::string& name, const std::string& dir);

// Throws Error(Setup) unless `dir` is a real directory (not a symlink) owned by us with
// no access for group or others.  With `create`, makes it (mode 0700) if missing.
// Returns false if it is missing and `create` is false.
bool check_private_dir(const std::string& dir, bool create);

// open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOATIME): without O_NOATIME every
// read() of a FIFO on a disk file system checks (and may update) the inode's access
// time, a measurable part of an exchange.  Falls back without it where not permitted.
int open_fifo_for_reading(const std::string& path);

// "a FIFO", "a regular file", "a directory", ... for messages.
std::string file_kind(unsigned mode);

}  // namespace bondsim::ipc
