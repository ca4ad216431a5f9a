#pragma once
// Runs ipc_test_peer (the other process of a two-process test) with its stdout on a
// pipe we read line by line and its stderr in a file; kills it if the test ends first.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::ipc::testing {

class PeerProcess {
 public:
  explicit PeerProcess(const std::vector<std::string>& args);
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // The next line of its stdout without the newline; nullopt on timeout or end of output.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  // Reads lines until one starts with `prefix`; returns it (nullopt on timeout / EOF).
  std::optional<std::string> expect_line(const std::string& prefix,
                                         std::chrono::milliseconds timeout = std::chrono::seconds(10));
  void kill(int sig);
  // The wait status; nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  std::string stderr_text() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string err_path_;
  std::string buffer_;
  bool reaped_ = false;
  int status_ = 0;
};

// A fresh private directory (mode 0700) under /tmp, removed with its content at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A name unique to this process and call, for pipes.
std::string unique_name(const std::string& stem);

}  // namespace bondsim::ipc::testing
