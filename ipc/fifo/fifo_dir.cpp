#include "ipc/fifo/fifo_dir.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ipc/protocol/error.h"

namespace bondsim::ipc {

namespace {
[[noreturn]] void setup_error(const std::string& text) { throw Error(Error::Kind::Setup, text); }

std::string mode_text(unsigned mode) {
  char b[8];
  std::snprintf(b, sizeof b, "%04o", mode & 07777u);
  return b;
}
}  // namespace

std::string file_kind(unsigned mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "a special file";
}

int open_fifo_for_reading(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOATIME);
  if (fd >= 0 || errno != EPERM) return fd;
  return ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
}

std::string default_fifo_dir() {
  const char* xdg = std::getenv("XDG_RUNTIME_DIR");
  if (xdg != nullptr && xdg[0] == '/') {
    struct stat st {};
    if (::stat(xdg, &st) == 0 && S_ISDIR(st.st_mode)) return std::string(xdg) + "/bondsim";
  }
  const char* tmp = std::getenv("TMPDIR");
  const std::string base = (tmp != nullptr && tmp[0] == '/') ? tmp : "/tmp";
  return base + "/bondsim-" + std::to_string(::geteuid());
}

void validate_pipe_name(const std::string& name) {
  if (name.empty() || name.size() > 64) {
    setup_error("pipe name '" + name + "' has " + std::to_string(name.size()) +
                " characters, expected 1 to 64");
  }
  if (name[0] == '.') setup_error("pipe name '" + name + "' starts with '.', expected a letter or digit");
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) {
      setup_error("pipe name '" + name + "' contains '" + std::string(1, c) +
                  "', expected only letters, digits, '.', '_' or '-'");
    }
  }
}

FifoPaths fifo_paths(const std::string& name, const std::string& dir) {
  validate_pipe_name(name);
  FifoPaths p;
  p.dir = dir.empty() ? default_fifo_dir() : dir;
  const std::string base = p.dir + "/" + name;
  p.c2s = base + ".c2s";
  p.s2c = base + ".s2c";
  p.lock = base + ".lock";
  p.client_lock = base + ".client";
  return p;
}

bool check_private_dir(const std::string& dir, bool create) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) {
    if (errno != ENOENT) setup_error("cannot inspect " + dir + ": " + std::strerror(errno));
    if (!create) return false;
    if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
      setup_error("cannot create the pipe directory " + dir + ": " + std::strerror(errno));
    }
    if (::lstat(dir.c_str(), &st) != 0) setup_error("cannot inspect " + dir + ": " + std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode)) {
    setup_error(dir + " is " + file_kind(st.st_mode) +
                ", expected a private directory for the pipes: refusing to use it");
  }
  if (st.st_uid != ::geteuid()) {
    setup_error(dir + " belongs to user " + std::to_string(st.st_uid) + ", expected user " +
                std::to_string(::geteuid()) + ": refusing to use another user's pipe directory");
  }
  if ((st.st_mode & 077u) != 0) {
    setup_error(dir + " has mode " + mode_text(st.st_mode) +
                ", expected 0700 (no access for group or others): refusing to use it");
  }
  return true;
}

}  // namespace bondsim::ipc
