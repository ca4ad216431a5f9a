#include "ipc/session/server.h"

#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <exception>
#include <iostream>
#include <thread>

#include "ipc/fifo/fifo_claim.h"
#include "ipc/fifo/fifo_listener.h"
#include "ipc/protocol/error.h"
#include "ipc/session/server_session.h"
#include "ipc/tcp/tcp_listener.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

std::string_view end_name(SessionEnd end) {
  switch (end) {
    case SessionEnd::Bye: return "bye";
    case SessionEnd::Rejected: return "rejected";
    case SessionEnd::PeerLost: return "peer lost";
    case SessionEnd::ProtocolError: return "protocol error";
    case SessionEnd::PeerError: return "peer error";
    case SessionEnd::HandlerFailed: return "handler failed";
    case SessionEnd::TimedOut: return "timed out";
    case SessionEnd::Stopped: return "stopped";
  }
  return "unknown";
}

struct Server::Impl {
  ServerOptions options;
  std::shared_ptr<Reactor> reactor = std::make_shared<Reactor>(Reactor::Stoppable::Yes);
  std::unique_ptr<FifoListener> fifo;
  std::unique_ptr<TcpListener> tcp;
  ContactHandler handler;
  std::thread thread;
  SessionSummary last;
  std::exception_ptr fatal;
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;

  void mark_finished() {
    std::lock_guard lock(mutex);
    finished = true;
    finished_cv.notify_all();
  }

  void report(const std::string& text) const {
    if (options.report) {
      options.report(text);
    } else {
      std::cerr << text << '\n';
    }
  }

  std::string describe() const { return fifo ? fifo->describe() : tcp->describe(); }

  std::unique_ptr<Connection> accept() { return fifo ? fifo->accept(kNoDeadline) : tcp->accept(kNoDeadline); }

  void run() {
    serve_all();
    mark_finished();
  }

  void serve_all() {
    try {
      report("waiting for a client on " + describe());
      while (true) {
        std::unique_ptr<Connection> c;
        try {
          c = accept();
        } catch (const Error& e) {
          if (e.kind() != Error::Kind::Stopped) throw;
          if (last.message.empty()) last.message = "stopped before any client connected to " + describe();
          last.end = SessionEnd::Stopped;
          return;
        }
        SessionSummary s = serve_session(*c, options, handler, [this](const std::string& t) { report(t); });
        c.reset();  // closes our ends, so a client still holding its own sees end of stream
        if (!s.started && s.end == SessionEnd::PeerLost) continue;  // not a session: wait on
        if (!s.welcomed && s.end != SessionEnd::Stopped) {
          // A refused handshake is not the session: a stray or hostile client must not
          // end the server its real client is about to connect to.
          if (options.on_refused) options.on_refused(s);
          report("waiting for a client on " + describe());
          continue;
        }
        last = std::move(s);
        if (options.on_session_end) options.on_session_end(last);
        if (!options.persist || last.end == SessionEnd::Stopped) return;
        report("waiting for the next client on " + describe());
      }
    } catch (...) {
      fatal = std::current_exception();
    }
  }
};

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<Server> Server::on_pipe(const std::string& name, ServerOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->options = std::move(options);
  impl->fifo = std::make_unique<FifoListener>(name, impl->options.fifo_dir, impl->options.cleanup_on_signal,
                                              impl->reactor);
  for (const auto& note : impl->fifo->claim().notes()) impl->report(note);
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

std::unique_ptr<Server> Server::on_tcp(const std::string& listen, ServerOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->options = std::move(options);
  if (impl->options.offer.token.empty()) {
    if (const char* t = std::getenv("BONDSIM_TOKEN")) impl->options.offer.token = t;
  }
  impl->tcp = std::make_unique<TcpListener>(listen, impl->options.offer.token, impl->reactor);
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

Server::~Server() {
  stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

void Server::start(Handler handler) {
  start(ContactHandler([h = std::move(handler)](const State& s, std::span<const std::size_t>) { return h(s); }));
}

void Server::start(ContactHandler handler) {
  if (impl_->thread.joinable()) throw Error(Error::Kind::Usage, "Server::start called twice");
  impl_->handler = std::move(handler);
  impl_->thread = std::thread([this] { impl_->run(); });
}

std::optional<SessionSummary> Server::wait_for(std::chrono::milliseconds timeout) {
  {
    std::unique_lock lock(impl_->mutex);
    if (!impl_->finished_cv.wait_for(lock, timeout, [&] { return impl_->finished || !impl_->thread.joinable(); })) {
      return std::nullopt;
    }
  }
  return wait();
}

SessionSummary Server::wait() {
  if (impl_->thread.joinable()) impl_->thread.join();
  if (impl_->fatal) std::rethrow_exception(impl_->fatal);
  return impl_->last;
}

void Server::stop() { impl_->reactor->request_stop(); }

std::string Server::endpoint() const { return impl_->describe(); }
std::uint16_t Server::port() const { return impl_->tcp ? impl_->tcp->port() : 0; }
std::string Server::fifo_dir() const { return impl_->fifo ? impl_->fifo->claim().paths().dir : std::string(); }

}  // namespace bondsim::ipc
