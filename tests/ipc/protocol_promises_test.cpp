// docs/protocol.md's promises, each checked against the in-process server with a raw
// client that speaks frames directly, over both transports: what the server says in
// ERROR and BYE, which sequence numbers it takes, and that a refused handshake is not
// the session (a stray client cannot end a server that was not started persistent).
#include <gtest/gtest.h>

#include "ipc/fifo/fifo_connect.h"
#include "ipc/protocol/encode.h"
#include "ipc/protocol/error.h"
#include "ipc/tcp/tcp_connect.h"
#include "ipc/transport/connection.h"
#include "ipc/transport/reactor.h"
#include "refusals.h"
#include "two_process.h"

namespace bondsim::ipc::testing {
namespace {

using namespace std::chrono_literals;

class Promises : public TwoProcess {
 protected:
  std::unique_ptr<Connection> raw_connect(const Server& s) {
    const Deadline by = deadline_after(5s);
    return tcp() ? tcp_connect("127.0.0.1:" + std::to_string(s.port()), by, reactor_)
                 : fifo_connect(name_, dir_.path(), by, reactor_);
  }
  // HELLO for `joints` signals in rad; returns the WELCOME.
  Welcome handshake(Connection& c, std::size_t joints = 6, std::vector<std::string> probes = {"Point1"},
                    std::string token = "") {
    std::vector<Signal> sig;
    for (std::size_t i = 0; i < joints; ++i) sig.push_back({"q" + std::to_string(i + 1) + "_rad", "rad"});
    c.send(Hello{sig, std::move(probes), std::move(token), "raw test client"}, deadline_after(5s));
    const Message m = c.receive(deadline_after(5s));
    const auto* w = std::get_if<Welcome>(&m);
    EXPECT_NE(w, nullptr) << "got " << type_name(type_of(m));
    return w ? *w : Welcome{};
  }
  static Message next(Connection& c) { return c.receive(deadline_after(10s)); }

  // A server with the fake handler and a client past its handshake: the opening most
  // promises start from.  The server is kept in `server_` for as long as the test runs.
  std::unique_ptr<Connection> welcomed_client() {
    server_ = local_server(server_options());
    server_->start(fake_handler());
    auto c = raw_connect(*server_);
    handshake(*c);
    return c;
  }

  std::unique_ptr<Server> server_;

  std::shared_ptr<Reactor> reactor_ = std::make_shared<Reactor>();
};

// protocol.md 2.1: "ERROR: the one it concerns or 0".
TEST_P(Promises, ErrorCarriesTheSeqOfTheStateItConcerns) {
  auto c = welcomed_client();
  c->send(State{1, 0.001, fake_joints(1, 6)}, deadline_after(5s));
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(next(*c)));
  c->send(State{2, 0.002, fake_joints(2, 5)}, deadline_after(5s));  // one value short
  const Message m = next(*c);
  const auto* e = std::get_if<ErrorReport>(&m);
  ASSERT_NE(e, nullptr) << type_name(type_of(m));
  EXPECT_EQ(e->seq, 2u) << e->text;
  EXPECT_NE(e->text.find("STATE seq 2, t = 0.002 s with 5 values, expected 6"), std::string::npos) << e->text;
}

TEST_P(Promises, ErrorAboutARepeatedSeqCarriesThatSeq) {
  auto c = welcomed_client();
  c->send(State{4, 0.001, fake_joints(4, 6)}, deadline_after(5s));
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(next(*c)));
  c->send(State{3, 0.002, fake_joints(3, 6)}, deadline_after(5s));
  const Message m = next(*c);
  const auto* e = std::get_if<ErrorReport>(&m);
  ASSERT_NE(e, nullptr) << type_name(type_of(m));
  EXPECT_EQ(e->seq, 3u) << e->text;
  EXPECT_NE(e->text.find("STATE seq 3, t = 0.002 s after seq 4, expected increasing"), std::string::npos) << e->text;
}

// A frame that cannot be decoded concerns no STATE: its ERROR carries 0.
TEST_P(Promises, ErrorAboutAMalformedFrameCarriesZero) {
  auto c = welcomed_client();
  c->send(State{1, 0.001, fake_joints(1, 6)}, deadline_after(5s));
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(next(*c)));
  std::vector<std::uint8_t> junk{'G', 'E', 'T', ' '};
  c->send_bytes(junk, deadline_after(5s));
  const Message m = next(*c);
  const auto* e = std::get_if<ErrorReport>(&m);
  ASSERT_NE(e, nullptr) << type_name(type_of(m));
  EXPECT_EQ(e->seq, 0u) << e->text;
  EXPECT_NE(e->text.find("byte 221: error: frame starting with 47 45 54 20"), std::string::npos) << e->text;
}

// protocol.md 2.1: the client's numbers only have to increase; a gap is not an error.
TEST_P(Promises, SequenceNumbersMayStartAnywhereAndSkip) {
  auto c = welcomed_client();
  for (std::uint64_t seq : {7u, 8u, 10u}) {
    c->send(State{seq, fake_time(seq), fake_joints(seq, 6)}, deadline_after(5s));
    const Message m = next(*c);
    const auto* p = std::get_if<ProbeReply>(&m);
    ASSERT_NE(p, nullptr) << type_name(type_of(m));
    EXPECT_EQ(p->seq, seq);
  }
  c->send(Bye{10}, deadline_after(5s));
  const Message m = next(*c);
  ASSERT_TRUE(std::holds_alternative<Bye>(m));
  EXPECT_EQ(std::get<Bye>(m).seq, 10u);
  const auto end = server_->wait_for(10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
  EXPECT_EQ(end->states, 3u);
}

// protocol.md 2.1: a client's BYE carries the seq of the last STATE it sent.
TEST_P(Promises, ClientByeMustCarryTheLastSeq) {
  auto c = welcomed_client();
  c->send(State{1, 0.001, fake_joints(1, 6)}, deadline_after(5s));
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(next(*c)));
  c->send(Bye{5}, deadline_after(5s));
  const Message m = next(*c);
  const auto* e = std::get_if<ErrorReport>(&m);
  ASSERT_NE(e, nullptr) << type_name(type_of(m));
  EXPECT_NE(e->text.find("error: BYE seq 5 after STATE seq 1, expected the seq of the last STATE sent (1)"),
            std::string::npos)
      << e->text;
  const auto end = server_->wait_for(10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::ProtocolError) << end->message;
}

// protocol.md 3: a server told to stop, here by its idle timeout, sends BYE unprompted.
TEST_P(Promises, IdleTimeoutSaysByeWithTheLastSeq) {
  ServerOptions o = server_options();
  o.idle_timeout = 200ms;
  auto server = local_server(o);
  server->start(fake_handler());
  auto c = raw_connect(*server);
  handshake(*c);
  c->send(State{3, 0.003, fake_joints(3, 6)}, deadline_after(5s));
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(next(*c)));
  const Message m = next(*c);  // nothing more is sent: the idle timeout strikes
  ASSERT_TRUE(std::holds_alternative<Bye>(m)) << type_name(type_of(m));
  EXPECT_EQ(std::get<Bye>(m).seq, 3u);
  const auto end = server->wait_for(10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::TimedOut) << end->message;
  EXPECT_NE(end->message.find("(idle timeout); said BYE"), std::string::npos) << end->message;
}

// protocol.md 2.2: WELCOME lists every probe the server has, whatever HELLO asked for.
TEST_P(Promises, WelcomeListsEveryProbeOfTheServer) {
  ServerOptions o = server_options();
  o.offer.probes = {"Point1", "Elbow", "Wrist"};
  auto server = local_server(o);
  server->start(fake_handler(3));
  auto c = raw_connect(*server);
  const Welcome w = handshake(*c, 6, {"Wrist"});
  EXPECT_EQ(w.probes, (std::vector<std::string>{"Point1", "Elbow", "Wrist"}));
  c->send(State{1, 0.001, fake_joints(1, 6)}, deadline_after(5s));
  const Message m = next(*c);
  ASSERT_TRUE(std::holds_alternative<ProbeReply>(m));
  EXPECT_EQ(std::get<ProbeReply>(m).points.size(), 3u);
}

// A refused handshake is not the session: a server started without persist serves the
// client that comes after a garbage one, a mismatched one and (TCP) a silent one.
TEST_P(Promises, RefusedHandshakesDoNotEndAServerWithoutPersist) {
  Refusals refused;
  ServerOptions o = server_options();
  o.handshake_timeout = 300ms;
  o.on_refused = refused.callback();
  auto server = local_server(o);
  server->start(fake_handler());
  {
    auto c = raw_connect(*server);
    std::vector<std::uint8_t> junk{'G', 'E', 'T', ' ', '/', ' '};
    c->send_bytes(junk, deadline_after(5s));
    const Message m = next(*c);
    ASSERT_TRUE(std::holds_alternative<Reject>(m)) << type_name(type_of(m));
  }
  const auto first = refused.wait(1);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->end, SessionEnd::ProtocolError) << first->message;
  {
    auto c = raw_connect(*server);
    std::vector<Signal> sig{{"q1_rad", "rad"}};
    c->send(Hello{sig, {"Point1"}, "", "raw test client"}, deadline_after(5s));
    const Message m = next(*c);
    ASSERT_TRUE(std::holds_alternative<Reject>(m)) << type_name(type_of(m));
  }
  const auto second = refused.wait(2);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->end, SessionEnd::Rejected) << second->message;
  std::size_t expected_refusals = 2;
  if (tcp()) {  // over pipes a writer that never writes is invisible (fault_test.cpp)
    auto c = raw_connect(*server);
    const auto third = refused.wait(3);
    ASSERT_TRUE(third.has_value());
    EXPECT_EQ(third->end, SessionEnd::TimedOut) << third->message;
    expected_refusals = 3;
  }
  EXPECT_FALSE(server->wait_for(0ms).has_value()) << "the server ended on a refused handshake";
  Client good = Client::connect(endpoint_of(*server), client_options());
  EXPECT_EQ(good.exchange(1, 0.5, fake_joints(1, 6)).points.size(), 1u);
  good.bye();
  const auto end = server->wait_for(10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
  EXPECT_FALSE(refused.wait(expected_refusals + 1, 0ms).has_value());
}

// protocol.md 3.2: end of stream inside a header has its own text.
TEST_P(Promises, EndOfStreamInAHeaderIsReportedAsSuch) {
  Refusals refused;
  ServerOptions o = server_options();
  o.on_refused = refused.callback();
  auto server = local_server(o);
  server->start(fake_handler());
  {
    auto c = raw_connect(*server);
    const std::vector<std::uint8_t> half = encode(Hello{{}, {}, "", "raw test client"});
    c->send_bytes(std::span(half).first(12), deadline_after(5s));
  }  // closed: end of stream after 12 bytes
  const auto r = refused.wait(1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->end, SessionEnd::PeerLost) << r->message;
  EXPECT_NE(r->message.find("byte 0: error: end of stream after 12 of the 28 header bytes, expected the rest of "
                            "the frame (the peer died or closed mid-frame)"),
            std::string::npos)
      << r->message;
}

// protocol.md 1.2: a second TCP client during a session is not answered until the
// session ends; a persistent server then serves it.
TEST_P(Promises, ASecondTcpClientWaitsUnansweredUntilTheSessionEnds) {
  if (!tcp()) GTEST_SKIP() << "over pipes a second client fails at once (FifoSetup.OneClientAtATime)";
  ServerOptions o = server_options();
  o.persist = true;
  auto server = local_server(o);
  server->start(fake_handler());
  Client first = Client::connect(endpoint_of(*server), client_options());
  EXPECT_EQ(first.exchange(1, 0.001, fake_joints(1, 6)).seq, 1u);
  auto second = raw_connect(*server);  // the kernel accepts it (the listen backlog)
  std::vector<Signal> sig;
  for (int i = 1; i <= 6; ++i) sig.push_back({"q" + std::to_string(i) + "_rad", "rad"});
  second->send(Hello{sig, {"Point1"}, "", "second client"}, deadline_after(5s));
  try {
    second->receive(deadline_after(300ms));
    ADD_FAILURE() << "the second client was answered during the first one's session";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Timeout) << e.what();
  }
  EXPECT_EQ(first.exchange(2, 0.002, fake_joints(2, 6)).seq, 2u) << "the first client is undisturbed";
  first.bye();
  const Message m = next(*second);  // its HELLO is read now
  EXPECT_TRUE(std::holds_alternative<Welcome>(m)) << type_name(type_of(m));
}

// protocol.md 3.2: a handshake timeout closes the connection without a REJECT.
TEST_P(Promises, NoRejectOnAHandshakeTimeout) {
  if (!tcp()) GTEST_SKIP() << "over pipes a writer that never writes is invisible (no handshake to time out)";
  Refusals refused;
  ServerOptions o = server_options();
  o.handshake_timeout = 200ms;
  o.on_refused = refused.callback();
  auto server = local_server(o);
  server->start(fake_handler());
  auto c = raw_connect(*server);
  try {
    const Message m = next(*c);
    ADD_FAILURE() << "got " << type_name(type_of(m)) << " after the handshake timeout";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::PeerLost) << e.what();
  }
  const auto r = refused.wait(1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->end, SessionEnd::TimedOut) << r->message;
}

INSTANTIATE_TEST_SUITE_P(Transports, Promises, ::testing::Values(false, true), transport_name);

// TCP only: tokens.
class TokenPromises : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv("BONDSIM_TOKEN"); }
  static ServerOptions options(std::string token, std::vector<std::string>* reports, Refusals* refused) {
    ServerOptions o;
    o.offer = {std::vector<std::string>(2, "rad"), {"Point1"}, std::move(token), "test"};
    o.report = [reports](const std::string& t) { reports->push_back(t); };
    if (refused) o.on_refused = refused->callback();
    return o;
  }
  static ClientOptions client(std::string token) {
    ClientOptions o;
    o.signals = {{"q1_rad", "rad"}, {"q2_rad", "rad"}};
    o.token = std::move(token);
    return o;
  }
};

// The first thing an issue found from a second network namespace: "session 1 ended
// (rejected)", and the real client then found nothing listening.
TEST_F(TokenPromises, AWrongTokenDoesNotEndAServerWithoutPersist) {
  std::vector<std::string> reports;
  Refusals refused;
  auto s = Server::on_tcp("0.0.0.0:0", options("s3cret", &reports, &refused));
  s->start([](const State& st) { return fake_probes(st, 1); });
  const Endpoint where = parse_endpoint("127.0.0.1:" + std::to_string(s->port()));
  try {
    Client::connect(where, client("guess"));
    ADD_FAILURE() << "a wrong token was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Rejected) << e.what();
  }
  const auto r = refused.wait(1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->end, SessionEnd::Rejected);
  EXPECT_NE(r->message.find("the token does not match"), std::string::npos) << r->message;
  Client c = Client::connect(where, client("s3cret"));
  EXPECT_EQ(c.exchange(1, 0.5, fake_joints(1, 2)), fake_probes(State{1, 0.5, fake_joints(1, 2)}, 1));
  c.bye();
  const auto end = s->wait_for(10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
}

// protocol.md 3.1: a token sent to a server that has none is accepted, and said so.
TEST_F(TokenPromises, ATokenSentToAServerWithoutOneIsAcceptedWithANote) {
  std::vector<std::string> reports;
  auto s = Server::on_tcp("0", options("", &reports, nullptr));
  s->start([](const State& st) { return fake_probes(st, 1); });
  Client c = Client::connect(parse_endpoint("127.0.0.1:" + std::to_string(s->port())), client("unneeded"));
  EXPECT_EQ(c.exchange(1, 0.5, fake_joints(1, 2)).points.size(), 1u);
  c.bye();
  ASSERT_TRUE(s->wait_for(10s).has_value());  // reports is ours again
  bool noted = false;
  for (const auto& t : reports)
    noted = noted || t.find("sent a token, but this server requires none") != std::string::npos;
  EXPECT_TRUE(noted) << "no note among " << reports.size() << " reports";
}

}  // namespace
}  // namespace bondsim::ipc::testing
