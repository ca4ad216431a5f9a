#include "ipc/fifo/fifo_connect.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "ipc/fifo/fifo_dir.h"
#include "ipc/fifo/fifo_stream.h"
#include "ipc/fifo/signals.h"
#include "ipc/protocol/error.h"
#include "ipc/transport/connection.h"

namespace bondsim::ipc {

namespace {

[[noreturn]] void setup_error(const std::string& text) { throw Error(Error::Kind::Setup, text); }

// Why the last attempt did not connect, for the final message.
enum class Missing { Directory, Fifo, Server };

// Refuses anything at a FIFO path that is not a FIFO of ours; false if it is absent.
bool check_fifo(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    setup_error("cannot inspect " + path + ": " + std::strerror(errno));
  }
  if (!S_ISFIFO(st.st_mode)) {
    setup_error(path + " is " + file_kind(st.st_mode) + ", expected the server's FIFO: refusing to use it");
  }
  if (st.st_uid != ::geteuid()) {
    setup_error(path + " is a FIFO of user " + std::to_string(st.st_uid) + ", expected one of user " +
                std::to_string(::geteuid()) + ": refusing to use another user's pipe");
  }
  return true;
}

// One client per name: the flock is held for the life of the connection.
int take_client_lock(const FifoPaths& p, const std::string& name) {
  const int fd = ::open(p.client_lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) setup_error("cannot open " + p.client_lock + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char b[32] = {};
    const ssize_t n = ::pread(fd, b, sizeof b - 1, 0);
    ::close(fd);
    std::string who = n > 0 ? " (process " + std::string(b, static_cast<std::size_t>(n - (b[n - 1] == '\n'))) + ")"
                            : std::string();
    setup_error("another client" + who + " is connected to pipe '" + name +
                "', expected it to be free: one client at a time");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    // Only informational: the flock is what counts.
  }
  return fd;
}

}  // namespace

std::unique_ptr<Connection> fifo_connect(const std::string& name, const std::string& dir, Deadline deadline,
                                         std::shared_ptr<Reactor> reactor) {
  const FifoPaths p = fifo_paths(name, dir);
  const auto start = Clock::now();
  ignore_sigpipe();
  Missing missing = Missing::Directory;
  int lock_fd = -1;
  while (true) {
    if (check_private_dir(p.dir, /*create=*/false)) {
      missing = Missing::Fifo;
      if (check_fifo(p.c2s) && check_fifo(p.s2c)) {
        missing = Missing::Server;
        if (lock_fd < 0) lock_fd = take_client_lock(p, name);
        const int in = open_fifo_for_reading(p.s2c);
        if (in >= 0) {
          const int out = ::open(p.c2s.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
          if (out >= 0) {
            // Non-blocking opens of a FIFO cannot follow a swapped-in symlink to a
            // non-FIFO unnoticed: check what we actually opened.
            struct stat a {}, b {};
            if (::fstat(in, &a) != 0 || ::fstat(out, &b) != 0 || !S_ISFIFO(a.st_mode) || !S_ISFIFO(b.st_mode)) {
              ::close(in);
              ::close(out);
              ::close(lock_fd);
              setup_error("the pipes of '" + name + "' in " + p.dir + " are not FIFOs");
            }
            auto stream = std::make_unique<FifoStream>(std::move(reactor), in, out, lock_fd);
            return std::make_unique<Connection>(std::move(stream),
                                                "the server on pipe '" + name + "' (" + p.dir + ")");
          }
          const int err = errno;
          ::close(in);
          if (err != ENXIO && err != ENOENT) {  // ENXIO: the FIFOs exist but nobody serves them
            ::close(lock_fd);
            setup_error("cannot open " + p.c2s + ": " + std::strerror(err));
          }
        } else if (errno != ENOENT) {
          const int err = errno;
          ::close(lock_fd);
          setup_error("cannot open " + p.s2c + ": " + std::strerror(err));
        }
      }
    }
    if (Clock::now() + std::chrono::milliseconds(10) >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (lock_fd >= 0) ::close(lock_fd);
  const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
  std::string why;
  switch (missing) {
    case Missing::Directory: why = "the pipe directory " + p.dir + " does not exist"; break;
    case Missing::Fifo: why = p.c2s + " does not exist"; break;
    case Missing::Server: why = p.c2s + " exists but no server has it open (left over from a crashed run?)"; break;
  }
  throw Error(Error::Kind::ConnectFailed,
              "no server on pipe '" + name + "' after " + seconds_text(waited) + ": " + why +
                  "; expected a visualizer serving it (bondsim-visual serve SCRIPT --pipe " + name + ")");
}

}  // namespace bondsim::ipc
