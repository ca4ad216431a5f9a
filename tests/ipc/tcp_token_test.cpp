// TCP's access rule: loopback by default; beyond loopback only with a token, which the
// handshake then requires (from the option or $BONDSIM_TOKEN).
#include <gtest/gtest.h>

#include "fake_scene.h"
#include "ipc/protocol/error.h"
#include "ipc/session/client.h"
#include "ipc/session/server.h"

namespace bondsim::ipc::testing {
namespace {

ServerOptions options(const std::string& token = "") {
  ServerOptions o;
  o.offer = {std::vector<std::string>(2, "rad"), {"Point1"}, token, "test"};
  o.report = [](const std::string&) {};
  o.persist = true;
  return o;
}

ClientOptions client_options(const std::string& token = "") {
  ClientOptions o;
  o.signals = {{"q1_rad", "rad"}, {"q2_rad", "rad"}};
  o.token = token;
  o.connect_timeout = std::chrono::milliseconds(2000);
  return o;
}

std::pair<Error::Kind, std::string> error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return {e.kind(), e.what()};
  }
  ADD_FAILURE() << "no error";
  return {};
}

class TcpToken : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv("BONDSIM_TOKEN"); }
  void TearDown() override { ::unsetenv("BONDSIM_TOKEN"); }
};

TEST_F(TcpToken, ListensOnLoopbackByDefault) {
  auto s = Server::on_tcp("0", options());
  EXPECT_EQ(s->endpoint().rfind("TCP 127.0.0.1:", 0), 0u) << s->endpoint();
  EXPECT_GT(s->port(), 0);
}

TEST_F(TcpToken, RefusesToListenBeyondLoopbackWithoutAToken) {
  const auto [kind, text] = error_of([] { Server::on_tcp("0.0.0.0:0", options()); });
  EXPECT_EQ(kind, Error::Kind::Setup);
  EXPECT_EQ(text, "refusing to listen on 0.0.0.0:0 (0.0.0.0 is reachable from other computers) without a token, "
                  "expected --token TEXT or $BONDSIM_TOKEN (clients must then present it)");
  auto with_token = Server::on_tcp("0.0.0.0:0", options("s3cret"));
  EXPECT_GT(with_token->port(), 0);
}

TEST_F(TcpToken, HandshakeRequiresTheToken) {
  auto s = Server::on_tcp("0.0.0.0:0", options("s3cret"));
  s->start([](const State& st) { return fake_probes(st, 1); });
  const Endpoint where = parse_endpoint("127.0.0.1:" + std::to_string(s->port()));
  auto [kind, text] = error_of([&] { Client::connect(where, client_options()); });
  EXPECT_EQ(kind, Error::Kind::Rejected);
  EXPECT_NE(text.find("the server requires a token"), std::string::npos) << text;
  std::tie(kind, text) = error_of([&] { Client::connect(where, client_options("guess")); });
  EXPECT_EQ(kind, Error::Kind::Rejected);
  EXPECT_NE(text.find("the token does not match"), std::string::npos) << text;
  Client c = Client::connect(where, client_options("s3cret"));
  EXPECT_EQ(c.exchange(1, 0.5, fake_joints(1, 2)), fake_probes(State{1, 0.5, fake_joints(1, 2)}, 1));
}

TEST_F(TcpToken, TokenFromTheEnvironmentOnBothSides) {
  ::setenv("BONDSIM_TOKEN", "from-env", 1);
  auto s = Server::on_tcp("0.0.0.0:0", options());
  s->start([](const State& st) { return fake_probes(st, 1); });
  Client c = Client::connect(parse_endpoint("127.0.0.1:" + std::to_string(s->port())), client_options());
  EXPECT_EQ(c.exchange(1, 0.0, fake_joints(1, 2)).points.size(), 1u);
}

TEST_F(TcpToken, BusyPortIsASetupError) {
  auto first = Server::on_tcp("0", options());
  const auto [kind, text] = error_of([&] { Server::on_tcp(std::to_string(first->port()), options()); });
  EXPECT_EQ(kind, Error::Kind::Setup);
  EXPECT_NE(text.find("cannot listen on 127.0.0.1:" + std::to_string(first->port()) + ": Address already in use"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace bondsim::ipc::testing
