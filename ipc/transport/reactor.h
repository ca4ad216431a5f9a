#pragma once
// Internal (only .cpp files include it): the Boost.Asio event loop one side of a
// connection runs in its own thread, with deadlines and a thread-safe stop request.
// It serves the infrequent waits (accept, connect, resolve, the first client): `start
// async op; run the loop until it completes, the deadline passes or a stop is
// requested; on timeout cancel and drain`, so no handler outlives the call that started
// it.  Reads and writes of an established connection use readiness.h instead.

#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

#include "ipc/transport/byte_stream.h"
#include "ipc/transport/deadline.h"

namespace bondsim::ipc {

class Reactor {
 public:
  enum class Wait { Done, TimedOut, Stopped };

  // Only a stoppable reactor (a server's) has a stop eventfd: every wait of a client
  // then polls one descriptor fewer.
  enum class Stoppable { No, Yes };
  explicit Reactor(Stoppable s = Stoppable::No)
      : stop_fd_(s == Stoppable::Yes ? ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK) : -1) {}
  ~Reactor() {
    if (stop_fd_ >= 0) ::close(stop_fd_);
  }
  Reactor(const Reactor&) = delete;
  Reactor& operator=(const Reactor&) = delete;

  boost::asio::io_context& io() { return io_; }
  // Readable once a stop is requested: for wait_ready() (readiness.h); -1 if not stoppable.
  int stop_fd() const { return stop_fd_; }

  // Thread-safe: a waiting run_until() or wait_ready() returns Stopped, and so does
  // every later one.
  void request_stop() {
    stop_.store(true);
    const std::uint64_t one = 1;
    if (stop_fd_ >= 0 && ::write(stop_fd_, &one, sizeof one) < 0) {
      // Only fails if the counter is saturated, i.e. it is readable already.
    }
    boost::asio::post(io_, [] {});  // wakes the loop; queued handlers survive restart()
  }
  bool stop_requested() const { return stop_.load(); }

  template <class Pred>
  Wait run_until(Pred done, Deadline deadline) {
    while (!done()) {
      if (stop_.load()) return Wait::Stopped;
      if (io_.stopped()) io_.restart();
      if (deadline == kNoDeadline) {
        io_.run_one();
      } else {
        const auto now = Clock::now();
        if (now >= deadline) {
          // One look at what is ready before giving up: a completion that arrived while
          // this thread was not running (a loaded machine) is not hidden by the deadline.
          io_.poll();
          return done() ? Wait::Done : Wait::TimedOut;
        }
        io_.run_one_for(deadline - now);
      }
    }
    return Wait::Done;
  }

  // After cancelling an operation: runs the loop until its (aborted) handler has run.
  template <class Pred>
  void drain(Pred done) {
    while (!done()) {
      if (io_.stopped()) io_.restart();
      io_.run_one();
    }
  }

 private:
  boost::asio::io_context io_{1};  // one thread runs it
  std::atomic<bool> stop_{false};
  int stop_fd_;
};

// Status of a finished asio operation, for ByteStream::Result.
ByteStream::Result result_of(const boost::system::error_code& ec, std::size_t bytes,
                             Reactor::Wait wait);

// One async operation to completion under a deadline.  `start(handler)` starts it with a
// handler(error_code, size_t); `cancel()` cancels it.
template <class Start, class Cancel>
ByteStream::Result run_op(Reactor& reactor, Start start, Cancel cancel, Deadline deadline) {
  bool done = false;
  boost::system::error_code ec;
  std::size_t n = 0;
  start([&](const boost::system::error_code& e, std::size_t k) {
    done = true;
    ec = e;
    n = k;
  });
  const Reactor::Wait w = reactor.run_until([&] { return done; }, deadline);
  if (w != Reactor::Wait::Done) {
    cancel();
    reactor.drain([&] { return done; });
  }
  return result_of(ec, n, w);
}

}  // namespace bondsim::ipc
