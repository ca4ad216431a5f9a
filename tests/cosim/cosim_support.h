#pragma once
// What the co-simulation tests share: the two real programs (bondsim, bondsim-visual)
// run as processes with their output in files, a scratch folder per test, pipe names
// of our own, and the results CSV read back with bondsim's own reader.

#include <algorithm>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bondsim/plot/csv_table.h"

extern char** environ;

namespace bondsim::cosim_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

inline std::string project_path(const std::string& relative) { return std::string(BONDSIM_SOURCE_DIR) + "/" + relative; }
inline std::string bondsim_exe() { return BONDSIM_EXE; }
inline std::string visual_exe() { return BONDSIM_VISUAL_EXE; }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder, removed with its contents when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string stem = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
    for (char& c : stem)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / ("bondsim-cosim-" + stem + "-" + std::to_string(std::random_device{}()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// A pipe name no other test (or run of the suite) uses.
inline std::string unique_pipe(const std::string& stem) {
  static int n = 0;
  return "cosimtest-" + stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(++n);
}

// A program running with its stdout and stderr in files; killed if the test ends first.
class Process {
 public:
  Process(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
          const std::vector<std::string>& env_extra = {})
      : out_(out), err_(err) {
    std::vector<std::string> a = args;
    std::vector<char*> argv;
    for (std::string& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_strings(env_extra);
    for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
    std::vector<char*> envp;
    for (std::string& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = ::posix_spawn(&pid_, argv[0], &files, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&files);
    if (rc != 0) {
      pid_ = -1;
      ADD_FAILURE() << "cannot start " << args[0];
    }
  }
  ~Process() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      wait(milliseconds(5000));
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  void kill(int sig) const { ::kill(pid_, sig); }
  // The wait status once it has exited, nullopt if still running after `timeout`.
  std::optional<int> wait(milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (!status_) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = st;
        break;
      }
      if (Clock::now() >= deadline) break;
      std::this_thread::sleep_for(milliseconds(2));
    }
    return status_;
  }
  // Exit status, -1 if it did not exit normally (or did not end within the timeout).
  int exit_code(milliseconds timeout = milliseconds(120000)) {
    const auto st = wait(timeout);
    return st && WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }
  // Waits until its stdout (or stderr) holds `text`; false on timeout or exit.
  bool wait_for_output(const std::string& text, milliseconds timeout, bool in_stderr = false) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if ((in_stderr ? err() : out()).find(text) != std::string::npos) return true;
      if (wait(milliseconds(0))) return (in_stderr ? err() : out()).find(text) != std::string::npos;
      std::this_thread::sleep_for(milliseconds(5));
    }
    return false;
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  fs::path out_, err_;
};

// Waits until `csv` holds at least `rows` complete data rows (lines after the header),
// while `writer` runs; false on timeout or if the writer ended first.  A run that is
// writing rows is mid-run: the condition a fault test waits for before it strikes.
inline bool wait_for_csv_rows(Process& writer, const fs::path& csv, std::size_t rows, milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const std::string text = fs::exists(csv) ? slurp(csv) : std::string();
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (lines > rows) return true;
    if (writer.wait(milliseconds(0))) return false;
    std::this_thread::sleep_for(milliseconds(1));
  }
  return false;
}

// `bondsim-visual serve ARGS...` started and ready to accept a client (its "ready" line).
inline std::unique_ptr<Process> start_serve(const TempDir& dir, const std::string& tag,
                                            const std::vector<std::string>& args) {
  std::vector<std::string> all{visual_exe(), "serve"};
  all.insert(all.end(), args.begin(), args.end());
  auto p = std::make_unique<Process>(all, dir / (tag + ".out"), dir / (tag + ".err"));
  EXPECT_TRUE(p->wait_for_output("ready ", milliseconds(30000))) << p->err();
  return p;
}

inline std::unique_ptr<Process> start_bondsim(const TempDir& dir, const std::string& tag,
                                              const std::vector<std::string>& args,
                                              const std::vector<std::string>& env_extra = {}) {
  std::vector<std::string> all{bondsim_exe()};
  all.insert(all.end(), args.begin(), args.end());
  return std::make_unique<Process>(all, dir / (tag + ".out"), dir / (tag + ".err"), env_extra);
}

inline std::size_t column(const plot::CsvTable& t, const std::string& name) {
  const std::size_t c = t.find(name);
  if (c == t.names.size()) throw std::runtime_error("no column " + name + " in " + t.file.string());
  return c;
}

// Frame files frame_NNNNN.png in a folder.
inline std::size_t count_frames(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") ++n;
  }
  return n;
}

}  // namespace bondsim::cosim_test
