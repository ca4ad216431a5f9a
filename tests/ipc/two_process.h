#pragma once
// The fixture of the two-process tests, run once over named pipes and once over TCP:
// it starts ipc_test_peer as the server or the client, and builds the matching
// in-process Client or Server.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "fake_scene.h"
#include "ipc/session/client.h"
#include "ipc/session/server.h"
#include "peer_process.h"

namespace bondsim::ipc::testing {

class TwoProcess : public ::testing::TestWithParam<bool> {
 protected:
  bool tcp() const { return GetParam(); }

  // Starts the fake visualizer and waits until it accepts clients.
  std::unique_ptr<PeerProcess> spawn_server(std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"server"};
    if (tcp()) {
      args.insert(args.end(), {"--listen", "0"});
    } else {
      args.insert(args.end(), {"--pipe", name_, "--dir", dir_.path()});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    auto p = std::make_unique<PeerProcess>(args);
    const auto line = p->expect_line("listening ");
    EXPECT_TRUE(line.has_value()) << "the server did not start: " << p->stderr_text();
    if (line) port_ = line->substr(10);
    return p;
  }

  // Starts the fake dynamics against `server` (in this process).
  std::unique_ptr<PeerProcess> spawn_client(const Server& server, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"client"};
    if (tcp()) {
      args.insert(args.end(), {"--connect", "127.0.0.1:" + std::to_string(server.port())});
    } else {
      args.insert(args.end(), {"--pipe", name_, "--dir", dir_.path()});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<PeerProcess>(args);
  }

  Endpoint endpoint_of(const Server& s) const {
    return parse_endpoint(tcp() ? "127.0.0.1:" + std::to_string(s.port()) : name_);
  }

  Endpoint endpoint() const { return parse_endpoint(tcp() ? "127.0.0.1:" + port_ : name_); }

  ClientOptions client_options(std::size_t joints = 6) const {
    ClientOptions o;
    for (std::size_t i = 0; i < joints; ++i) o.signals.push_back({"q" + std::to_string(i + 1) + "_rad", "rad"});
    o.probes = {"Point1"};
    o.fifo_dir = dir_.path();
    o.connect_timeout = std::chrono::milliseconds(3000);
    return o;
  }

  ServerOptions server_options(std::size_t joints = 6) {
    ServerOptions o;
    o.offer = {std::vector<std::string>(joints, "rad"), {"Point1"}, "", "in-test visualizer"};
    o.fifo_dir = dir_.path();
    o.report = [this](const std::string& t) { reports_.push_back(t); };
    return o;
  }

  std::unique_ptr<Server> local_server(ServerOptions o) {
    return tcp() ? Server::on_tcp("0", std::move(o)) : Server::on_pipe(name_, std::move(o));
  }

  static Server::Handler fake_handler(std::size_t probes = 1) {
    return [probes](const State& s) { return fake_probes(s, probes); };
  }

  TempDir dir_;
  std::string name_ = unique_name("robot");
  std::string port_;
  std::vector<std::string> reports_;  // written by the server thread until wait() returns
};

inline std::string transport_name(const ::testing::TestParamInfo<bool>& info) {
  return info.param ? "Tcp" : "Pipe";
}

}  // namespace bondsim::ipc::testing
