#include "ipc/tcp/tcp_listener.h"

#include <boost/asio/ip/tcp.hpp>

#include "ipc/protocol/error.h"
#include "ipc/tcp/address.h"
#include "ipc/tcp/tcp_stream.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

namespace asio = boost::asio;
using asio::ip::tcp;

struct TcpListener::Impl {
  std::shared_ptr<Reactor> reactor;
  tcp::acceptor acceptor;
  tcp::endpoint local;
  explicit Impl(std::shared_ptr<Reactor> r) : reactor(std::move(r)), acceptor(reactor->io()) {}
};

TcpListener::TcpListener(const std::string& listen, const std::string& token, std::shared_ptr<Reactor> reactor)
    : impl_(std::make_unique<Impl>(std::move(reactor))) {
  const HostPort hp = parse_host_port(listen, "127.0.0.1", /*allow_port_zero=*/true);
  boost::system::error_code ec;
  tcp::resolver resolver(impl_->reactor->io());
  const auto results = resolver.resolve(hp.host, std::to_string(hp.port),
                                        tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || results.empty()) {
    throw Error(Error::Kind::Setup, "cannot listen on " + hp.text() + ": " +
                                        (ec ? ec.message() : std::string("the host has no address")));
  }
  const tcp::endpoint ep = results.begin()->endpoint();
  if (!ep.address().is_loopback() && token.empty()) {
    throw Error(Error::Kind::Setup,
                "refusing to listen on " + hp.text() + " (" + ep.address().to_string() +
                    " is reachable from other computers) without a token, expected --token TEXT or "
                    "$BONDSIM_TOKEN (clients must then present it)");
  }
  auto& a = impl_->acceptor;
  if (a.open(ep.protocol(), ec)) {
    throw Error(Error::Kind::Setup, "cannot listen on " + hp.text() + ": " + ec.message());
  }
  set_close_on_exec(a.native_handle());
  if (a.set_option(tcp::acceptor::reuse_address(true), ec) || a.bind(ep, ec) ||
      a.listen(asio::socket_base::max_listen_connections, ec)) {
    throw Error(Error::Kind::Setup, "cannot listen on " + hp.text() + ": " + ec.message());
  }
  impl_->local = a.local_endpoint();
}

TcpListener::~TcpListener() = default;

std::uint16_t TcpListener::port() const { return impl_->local.port(); }
bool TcpListener::loopback() const { return impl_->local.address().is_loopback(); }

std::string TcpListener::describe() const {
  return "TCP " + HostPort{impl_->local.address().to_string(), impl_->local.port()}.text();
}

std::unique_ptr<Connection> TcpListener::accept(Deadline deadline) {
  tcp::socket socket(impl_->reactor->io());
  bool done = false;
  boost::system::error_code ec;
  impl_->acceptor.async_accept(socket, [&](const boost::system::error_code& e) {
    done = true;
    ec = e;
  });
  const Reactor::Wait w = impl_->reactor->run_until([&] { return done; }, deadline);
  if (!done) {
    boost::system::error_code ignored;
    impl_->acceptor.cancel(ignored);
    impl_->reactor->drain([&] { return done; });
  }
  if (!done || ec == asio::error::operation_aborted || (w != Reactor::Wait::Done && ec)) {
    throw Error(w == Reactor::Wait::Stopped ? Error::Kind::Stopped : Error::Kind::Timeout,
                "no client connected to " + describe());
  }
  if (ec) throw Error(Error::Kind::Setup, "accept on " + describe() + " failed: " + ec.message());
  set_close_on_exec(socket.native_handle());
  set_no_delay(socket);
  boost::system::error_code pe;
  const tcp::endpoint peer = socket.remote_endpoint(pe);
  const std::string who =
      pe ? std::string("a client") : "the client " + HostPort{peer.address().to_string(), peer.port()}.text();
  return std::make_unique<Connection>(std::make_unique<TcpStream>(impl_->reactor, std::move(socket)),
                                      who + " on " + describe());
}

}  // namespace bondsim::ipc
