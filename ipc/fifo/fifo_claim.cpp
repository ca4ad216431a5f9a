#include "ipc/fifo/fifo_claim.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "ipc/fifo/signals.h"
#include "ipc/protocol/error.h"

namespace bondsim::ipc {

namespace {

[[noreturn]] void setup_error(const std::string& text) { throw Error(Error::Kind::Setup, text); }

std::string sys(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

long read_pid(int fd) {
  char b[32] = {};
  const ssize_t n = ::pread(fd, b, sizeof b - 1, 0);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(b, &end, 10);
  return pid > 0 ? pid : 0;
}

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

FifoClaim::FifoClaim(const std::string& name, const std::string& dir, bool cleanup_on_signal)
    : name_(name), paths_(fifo_paths(name, dir)) {
  check_private_dir(paths_.dir, /*create=*/true);
  take_lock();
  try {
    clear_stale();
    create_fifos();
  } catch (...) {
    if (c2s_ino_ != 0) ::unlink(paths_.c2s.c_str());
    if (s2c_ino_ != 0) ::unlink(paths_.s2c.c_str());
    ::unlink(paths_.lock.c_str());
    ::close(lock_fd_);
    throw;
  }
  if (cleanup_on_signal) {
    cleanup_ = std::make_unique<FifoCleanup>(
        std::vector<std::string>{paths_.c2s, paths_.s2c, next_c2s(), next_s2c(), paths_.client_lock, paths_.lock});
  }
  ignore_sigpipe();
}

FifoClaim::~FifoClaim() {
  cleanup_.reset();
  ::unlink(paths_.c2s.c_str());
  ::unlink(paths_.s2c.c_str());
  ::unlink(next_c2s().c_str());
  ::unlink(next_s2c().c_str());
  ::unlink(paths_.client_lock.c_str());
  // The lock file goes last, while we still hold its flock: a new server that opened it
  // meanwhile sees that its inode is no longer at the path and starts over (take_lock).
  ::unlink(paths_.lock.c_str());
  ::close(lock_fd_);
}

void FifoClaim::take_lock() {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(paths_.lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) {
      if (errno == ELOOP) setup_error(paths_.lock + " is a symbolic link, expected our lock file: refusing to use it");
      setup_error(sys("open the lock file", paths_.lock));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) {
      ::close(fd);
      setup_error(paths_.lock + " is " + file_kind(st.st_mode) + " of user " + std::to_string(st.st_uid) +
                  ", expected a lock file of our own: refusing to use it");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const long pid = read_pid(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        setup_error("pipe '" + name_ + "' is already served" +
                    (pid ? " by process " + std::to_string(pid) : std::string()) + " (" + paths_.lock +
                    " is locked), expected a free name: stop that server or choose another name");
      }
      errno = err;
      setup_error(sys("lock", paths_.lock));
    }
    struct stat now {};
    if (::stat(paths_.lock.c_str(), &now) == 0 && now.st_ino == st.st_ino && now.st_dev == st.st_dev) {
      lock_fd_ = fd;
      return;
    }
    ::close(fd);  // the previous server removed it between our open and our flock
  }
  setup_error("cannot get a stable lock on " + paths_.lock);
}

void FifoClaim::clear_stale() {
  const long old_pid = read_pid(lock_fd_);
  // Check both paths before removing either, so a refusal changes nothing.
  bool stale = false;
  std::string nc = next_c2s(), ns = next_s2c();
  for (const std::string* p : {&paths_.c2s, &paths_.s2c, &nc, &ns}) {
    struct stat st {};
    if (::lstat(p->c_str(), &st) != 0) {
      if (errno == ENOENT) continue;
      setup_error(sys("inspect", *p));
    }
    if (!S_ISFIFO(st.st_mode)) {
      setup_error(*p + " exists and is " + file_kind(st.st_mode) +
                  ", expected a FIFO of ours: refusing to replace it (remove it or choose another pipe name)");
    }
    if (st.st_uid != ::geteuid()) {
      setup_error(*p + " is a FIFO of user " + std::to_string(st.st_uid) + ", expected one of user " +
                  std::to_string(::geteuid()) + ": refusing to replace another user's pipe");
    }
    stale = true;
  }
  if (!stale) return;
  for (const std::string* p : {&paths_.c2s, &paths_.s2c, &nc, &ns}) ::unlink(p->c_str());
  std::string who = old_pid ? "process " + std::to_string(old_pid) : std::string("an earlier run");
  std::string state = old_pid && process_alive(old_pid) ? "which no longer serves it" : "which is no longer running";
  notes_.push_back("replaced the stale pipe pair " + paths_.dir + "/" + name_ + ".{c2s,s2c} left by " + who +
                   ", " + state);
}

void FifoClaim::make_fifo(const std::string& path, unsigned long long& ino) {
  struct stat st {};
  if (::mkfifo(path.c_str(), 0600) != 0) setup_error(sys("create the FIFO", path));
  if (::chmod(path.c_str(), 0600) != 0) setup_error(sys("set the mode of", path));  // whatever the umask
  if (::lstat(path.c_str(), &st) != 0) setup_error(sys("inspect", path));
  ino = st.st_ino;
  dev_ = st.st_dev;
}

void FifoClaim::create_fifos() {
  make_fifo(paths_.c2s, c2s_ino_);
  make_fifo(paths_.s2c, s2c_ino_);
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    setup_error(sys("write our pid to", paths_.lock));
  }
}

void FifoClaim::renew_fifos() {
  unsigned long long c2s = 0, s2c = 0;
  ::unlink(next_c2s().c_str());
  ::unlink(next_s2c().c_str());
  make_fifo(next_c2s(), c2s);
  make_fifo(next_s2c(), s2c);
  if (::rename(next_c2s().c_str(), paths_.c2s.c_str()) != 0) setup_error(sys("replace", paths_.c2s));
  c2s_ino_ = c2s;
  if (::rename(next_s2c().c_str(), paths_.s2c.c_str()) != 0) setup_error(sys("replace", paths_.s2c));
  s2c_ino_ = s2c;
}

bool FifoClaim::is_ours(int fd, const std::string& path) const {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISFIFO(st.st_mode)) return false;
  const unsigned long long ino = path == paths_.c2s ? c2s_ino_ : s2c_ino_;
  return st.st_ino == ino && st.st_dev == dev_;
}

}  // namespace bondsim::ipc
