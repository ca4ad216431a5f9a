#include "ipc/tcp/tcp_connect.h"

#include <boost/asio/error.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <thread>
#include <vector>

#include "ipc/protocol/error.h"
#include "ipc/tcp/address.h"
#include "ipc/tcp/tcp_stream.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"

namespace bondsim::ipc {

namespace asio = boost::asio;
using asio::ip::tcp;

std::unique_ptr<Connection> tcp_connect(const std::string& host_port, Deadline deadline,
                                        std::shared_ptr<Reactor> reactor) {
  const HostPort hp = parse_host_port(host_port, "", /*allow_port_zero=*/false);
  const auto start = Clock::now();
  std::string last_error = "no attempt made";
  bool answered = false;  // some attempt got a reply (a refusal), not only silence
  // Resolve once: a numeric address needs no resolver, and a name does not move while
  // we retry the connection.
  std::vector<tcp::endpoint> endpoints;
  boost::system::error_code ec;
  const asio::ip::address literal = asio::ip::make_address(hp.host, ec);
  if (!ec) {
    endpoints.emplace_back(literal, hp.port);
  } else {
    tcp::resolver resolver(reactor->io());
    bool resolved = false;
    tcp::resolver::results_type results;
    resolver.async_resolve(hp.host, std::to_string(hp.port), tcp::resolver::numeric_service,
                           [&](const boost::system::error_code& e, tcp::resolver::results_type r) {
                             resolved = true;
                             ec = e;
                             results = std::move(r);
                           });
    if (reactor->run_until([&] { return resolved; }, deadline) != Reactor::Wait::Done) {
      resolver.cancel();
      reactor->drain([&] { return resolved; });
      throw Error(Error::Kind::ConnectFailed, "cannot connect to " + hp.text() + ": resolving '" + hp.host +
                                                  "' did not finish within the connect timeout");
    }
    if (ec) {
      throw Error(Error::Kind::ConnectFailed, "cannot connect to " + hp.text() + ": cannot resolve '" + hp.host +
                                                  "': " + ec.message() + ", expected a host name or address");
    }
    for (const auto& r : results) endpoints.push_back(r.endpoint());
  }
  while (true) {
    // One endpoint after the other (e.g. ::1 then 127.0.0.1 for "localhost"), each
    // socket made close-on-exec before it connects.
    for (const auto& endpoint : endpoints) {
      tcp::socket socket(reactor->io());
      if (socket.open(endpoint.protocol(), ec)) {
        last_error = ec.message();
        continue;
      }
      set_close_on_exec(socket.native_handle());
      bool connected = false;
      socket.async_connect(endpoint, [&](const boost::system::error_code& e) {
        connected = true;
        ec = e;
      });
      if (reactor->run_until([&] { return connected; }, deadline) != Reactor::Wait::Done) {
        boost::system::error_code ignored;
        socket.close(ignored);
        reactor->drain([&] { return connected; });
        // The deadline cut this attempt short. When an earlier attempt was answered
        // ("Connection refused"), that answer says more than this one's silence, so it
        // stays; a slow machine can start the last retry just before the deadline.
        if (ec && ec != asio::error::operation_aborted) {
          last_error = ec.message();
        } else if (!answered) {
          last_error = "no answer to the connection attempt";
        }
        break;
      }
      if (!ec) {
        set_no_delay(socket);
        return std::make_unique<Connection>(std::make_unique<TcpStream>(std::move(reactor), std::move(socket)),
                                            "the server at " + hp.text());
      }
      last_error = ec.message();
      answered = true;
    }
    if (Clock::now() + std::chrono::milliseconds(20) >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
  throw Error(Error::Kind::ConnectFailed, "cannot connect to " + hp.text() + " (tried for " + seconds_text(waited) +
                                              "): " + last_error + "; expected a visualizer listening there "
                                              "(bondsim-visual serve SCRIPT --listen " + hp.text() + ")");
}

}  // namespace bondsim::ipc
