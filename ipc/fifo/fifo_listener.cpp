#include "ipc/fifo/fifo_listener.h"

#include <fcntl.h>
#include <unistd.h>

#include <boost/asio/posix/stream_descriptor.hpp>
#include <cerrno>
#include <cstring>

#include "ipc/fifo/fifo_claim.h"
#include "ipc/fifo/fifo_stream.h"
#include "ipc/protocol/error.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

namespace asio = boost::asio;

FifoListener::FifoListener(const std::string& name, const std::string& dir, bool cleanup_on_signal,
                           std::shared_ptr<Reactor> reactor)
    : claim_(std::make_unique<FifoClaim>(name, dir, cleanup_on_signal)), reactor_(std::move(reactor)) {}

FifoListener::~FifoListener() = default;

std::string FifoListener::describe() const {
  return "pipe '" + claim_->name() + "' (" + claim_->paths().dir + ")";
}

std::unique_ptr<Connection> FifoListener::accept(Deadline deadline) {
  const FifoPaths& p = claim_->paths();
  const int in = open_fifo_for_reading(p.c2s);
  if (in < 0) throw Error(Error::Kind::Setup, "cannot open " + p.c2s + ": " + std::strerror(errno));
  if (!claim_->is_ours(in, p.c2s)) {
    ::close(in);
    throw Error(Error::Kind::Setup, p.c2s + " was replaced by something else while we served it");
  }
  asio::posix::stream_descriptor waiting(reactor_->io(), in);
  bool ready = false;
  waiting.async_wait(asio::posix::descriptor_base::wait_read, [&](const boost::system::error_code&) { ready = true; });
  const Reactor::Wait w = reactor_->run_until([&] { return ready; }, deadline);
  if (!ready) {
    boost::system::error_code ignored;
    waiting.cancel(ignored);
    reactor_->drain([&] { return ready; });
    throw Error(w == Reactor::Wait::Stopped ? Error::Kind::Stopped : Error::Kind::Timeout,
                "no client connected to " + describe());
  }
  const int read_fd = waiting.release();
  // The client opened s2c for reading before it wrote, so this neither blocks nor
  // fails, unless the client has already gone again (ENXIO): then the session still
  // reads what it left (e.g. half a HELLO, which deserves a report) up to end of stream.
  const int out = ::open(p.s2c.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (out < 0 && errno != ENXIO) {
    ::close(read_fd);
    throw Error(Error::Kind::Setup, "cannot open " + p.s2c + ": " + std::strerror(errno));
  }
  if (out >= 0 && !claim_->is_ours(out, p.s2c)) {
    ::close(read_fd);
    ::close(out);
    throw Error(Error::Kind::Setup, p.s2c + " was replaced by something else while we served it");
  }
  // This client has both ends of this pair open: the next client gets a new pair.
  try {
    claim_->renew_fifos();
  } catch (...) {
    ::close(read_fd);
    if (out >= 0) ::close(out);
    throw;
  }
  auto stream = std::make_unique<FifoStream>(reactor_, read_fd, out);
  return std::make_unique<Connection>(std::move(stream), "the client on " + describe());
}

}  // namespace bondsim::ipc
