#include "ipc/tcp/tcp_connect.h"

#include <boost/asio/ip/tcp.hpp>
#include <thread>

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
  tcp::resolver resolver(reactor->io());
  while (true) {
    bool resolved = false;
    boost::system::error_code ec;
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
      last_error = "name resolution did not finish";
      break;
    }
    if (ec) {
      last_error = "cannot resolve '" + hp.host + "': " + ec.message();
      if (ec != asio::error::host_not_found_try_again) break;  // a name that does not exist stays so
    } else {
      // One endpoint after the other (e.g. ::1 then 127.0.0.1 for "localhost"), each
      // socket made close-on-exec before it connects.
      for (const auto& entry : results) {
        tcp::socket socket(reactor->io());
        if (socket.open(entry.endpoint().protocol(), ec)) {
          last_error = ec.message();
          continue;
        }
        set_close_on_exec(socket.native_handle());
        bool connected = false;
        socket.async_connect(entry.endpoint(), [&](const boost::system::error_code& e) {
          connected = true;
          ec = e;
        });
        if (reactor->run_until([&] { return connected; }, deadline) != Reactor::Wait::Done) {
          boost::system::error_code ignored;
          socket.close(ignored);
          reactor->drain([&] { return connected; });
          throw Error(Error::Kind::ConnectFailed,
                      "cannot connect to " + hp.text() + ": the connection attempt did not finish within the "
                      "connect timeout; expected a visualizer listening there");
        }
        if (!ec) {
          set_no_delay(socket);
          return std::make_unique<Connection>(std::make_unique<TcpStream>(std::move(reactor), std::move(socket)),
                                              "the server at " + hp.text());
        }
        last_error = ec.message();
      }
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
