#pragma once
// The handshakes a server refused (ServerOptions::on_refused), waited for from the test
// thread: a refused handshake does not end the server, so wait() cannot report it.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include "ipc/session/server.h"

namespace bondsim::ipc::testing {

// The refusals a server reports through on_refused, waited for from the test thread.
class Refusals {
 public:
  std::function<void(const SessionSummary&)> callback() {
    return [this](const SessionSummary& s) {
      std::lock_guard lock(mutex_);
      seen_.push_back(s);
      cv_.notify_all();
    };
  }
  // The n-th refusal (from 1), nullopt if it did not come within `timeout`.
  std::optional<SessionSummary> wait(std::size_t n, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return seen_.size() >= n; })) return std::nullopt;
    return seen_[n - 1];
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<SessionSummary> seen_;
};

}  // namespace bondsim::ipc::testing
