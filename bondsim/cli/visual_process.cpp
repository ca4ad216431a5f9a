#include "bondsim/cli/visual_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "ipc/fifo/fifo_dir.h"

extern char** environ;

namespace bondsim::cli {

namespace fs = std::filesystem;

namespace {

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::string find_visual_executable() {
  if (const char* env = std::getenv("BONDSIM_VISUAL"); env && *env) {
    if (is_executable(env)) return env;
    throw std::runtime_error(std::string("$BONDSIM_VISUAL is '") + env + "', expected an executable bondsim-visual");
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = self.parent_path();
    // Installed side by side, or the build tree (build/X/bondsim/cli/bondsim and
    // build/X/visual/cli/bondsim-visual).
    for (const fs::path& p : {dir / "bondsim-visual", dir.parent_path().parent_path() / "visual/cli/bondsim-visual"}) {
      tried.push_back(p.lexically_normal());
      if (is_executable(p)) return p.lexically_normal().string();
    }
  }
  if (const char* path = std::getenv("PATH")) {
    std::string all = path;
    std::size_t from = 0;
    while (from <= all.size()) {
      const std::size_t colon = std::min(all.find(':', from), all.size());
      const fs::path p = fs::path(all.substr(from, colon - from).empty() ? "." : all.substr(from, colon - from)) /
                         "bondsim-visual";
      if (is_executable(p)) return p.string();
      from = colon + 1;
    }
  }
  std::string where;
  for (const auto& p : tried) where += p.string() + ", ";
  throw std::runtime_error("cannot find bondsim-visual: looked at $BONDSIM_VISUAL (unset), " + where +
                           "and on PATH; set BONDSIM_VISUAL to its path");
}

std::string unique_pipe_name() {
  static std::atomic<unsigned> counter{0};
  return "bondsim-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

bool remove_dead_server_pipe(const std::string& pipe) {
  const ipc::FifoPaths p = ipc::fifo_paths(pipe, "");
  const int lock = ::open(p.lock.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
  if (lock < 0) return false;  // nothing left (or not ours to open)
  const bool free = ::flock(lock, LOCK_EX | LOCK_NB) == 0;
  bool removed = false;
  if (free) {
    for (const std::string& path : {p.c2s, p.s2c, p.c2s + ".next", p.s2c + ".next", p.client_lock, p.lock}) {
      struct stat st;
      if (::lstat(path.c_str(), &st) != 0 || st.st_uid != ::geteuid()) continue;
      if (!S_ISFIFO(st.st_mode) && !S_ISREG(st.st_mode)) continue;
      removed = ::unlink(path.c_str()) == 0 || removed;
    }
  }
  ::close(lock);
  return removed;
}

VisualProcess::VisualProcess(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&files);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_adddup2(&files, STDERR_FILENO, STDOUT_FILENO);
  // Its own process group (SIGINT from the terminal is ours to handle), and the default
  // signal dispositions and an empty mask whatever we have set for ourselves.
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGHUP);
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, static_cast<short>(POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF |
                                                     POSIX_SPAWN_SETSIGMASK));
  const int rc = ::posix_spawn(&pid_, exe.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  }
}

VisualProcess::~VisualProcess() { stop(); }

void VisualProcess::stop() {
  if (pid_ < 0 || status_) return;
  if (running()) {
    ::kill(pid_, SIGTERM);
    if (!wait_for(std::chrono::seconds(2))) {
      ::kill(pid_, SIGKILL);
      reap(0);
    }
  }
}

void VisualProcess::reap(int options) {
  if (status_ || pid_ < 0) return;
  int st = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &st, options);
  } while (r < 0 && errno == EINTR);
  if (r == pid_) status_ = st;
}

bool VisualProcess::running() {
  reap(WNOHANG);
  return !status_;
}

std::optional<int> VisualProcess::wait_for(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

std::string VisualProcess::describe(int wait_status) {
  if (WIFEXITED(wait_status)) return "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* name = sigabbrev_np(sig);
    return std::string("was killed by ") + (name ? std::string("SIG") + name : "signal " + std::to_string(sig));
  }
  return "ended with wait status " + std::to_string(wait_status);
}

}  // namespace bondsim::cli
