// Faults with real processes over pipes and TCP: a peer killed with SIGKILL (the other
// side notices within a second and says so), garbage, truncated frames, a huge length
// field, wrong magic or version, a peer that never answers, a server that is not there.
#include <gtest/gtest.h>

#include <atomic>
#include <signal.h>
#include <sys/wait.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "ipc/protocol/error.h"
#include "refusals.h"
#include "two_process.h"

namespace bondsim::ipc::testing {
namespace {

using namespace std::chrono_literals;

class Fault : public TwoProcess {};

// The requirement's bound for noticing a dead peer; the mechanism (end of stream,
// broken pipe) is immediate, so this leaves a wide margin on a loaded machine.
constexpr auto kNoticeWithin = 1000ms;

struct Thrown {
  Error::Kind kind = Error::Kind::Usage;
  std::string text;
  std::chrono::milliseconds after{0};
};

template <class F>
Thrown thrown_by(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  try {
    f();
  } catch (const Error& e) {
    return {e.kind(), e.what(), std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start)};
  }
  ADD_FAILURE() << "no ipc::Error thrown";
  return {};
}

TEST_P(Fault, ServerKilledWhileTheClientWaits) {
  auto server = spawn_server({"--behaviour", "silent", "--after", "3"});
  ClientOptions o = client_options();
  o.reply_timeout = 20s;  // longer than the test: only the death can end the wait
  Client c = Client::connect(endpoint(), o);
  for (std::uint64_t seq = 1; seq <= 3; ++seq) c.exchange(seq, fake_time(seq), fake_joints(seq, 6));
  // The server is killed once it holds STATE 4 unanswered (its line says so); the bound
  // is measured from the kill, whenever the loaded machine gets round to it.
  std::atomic<std::int64_t> killed_at_ns{0};
  bool saw_state = false;
  std::thread killer([&] {
    saw_state = server->expect_line("silent after STATE seq 4", 20s).has_value();
    killed_at_ns = std::chrono::steady_clock::now().time_since_epoch().count();
    server->kill(SIGKILL);
  });
  const Thrown t = thrown_by([&] { c.exchange(4, fake_time(4), fake_joints(4, 6)); });
  const auto noticed_at = std::chrono::steady_clock::now();
  killer.join();
  EXPECT_TRUE(saw_state) << server->stderr_text();
  EXPECT_EQ(t.kind, Error::Kind::PeerLost) << t.text;
  const std::chrono::steady_clock::time_point killed_at{std::chrono::steady_clock::duration(killed_at_ns.load())};
  EXPECT_LT(noticed_at - killed_at, kNoticeWithin) << t.text;
  EXPECT_NE(t.text.find("lost the connection while waiting for the PROBE of STATE seq 4"), std::string::npos) << t.text;
}

TEST_P(Fault, ServerKilledBetweenExchanges) {
  auto server = spawn_server();
  Client c = Client::connect(endpoint(), client_options());
  c.exchange(1, 0.0, fake_joints(1, 6));
  server->kill(SIGKILL);
  ASSERT_TRUE(server->wait(5s).has_value());
  const Thrown t = thrown_by([&] {
    for (std::uint64_t seq = 2; seq < 10; ++seq) c.exchange(seq, fake_time(seq), fake_joints(seq, 6));
  });
  EXPECT_EQ(t.kind, Error::Kind::PeerLost) << t.text;
  EXPECT_LT(t.after, kNoticeWithin);
}

TEST_P(Fault, StreamingClientNoticesAKilledServer) {
  auto server = spawn_server();
  Client c = Client::connect(endpoint(), client_options());
  c.send_state(1, 0.0, fake_joints(1, 6));
  server->kill(SIGKILL);
  ASSERT_TRUE(server->wait(5s).has_value());
  const Thrown t = thrown_by([&] {
    for (std::uint64_t seq = 2; seq < 1000; ++seq) {
      c.send_state(seq, fake_time(seq), fake_joints(seq, 6));
      c.poll_replies();
    }
  });
  EXPECT_EQ(t.kind, Error::Kind::PeerLost) << t.text;
  EXPECT_LT(t.after, kNoticeWithin);
}

TEST_P(Fault, ClientKilledMidRun) {
  auto server = local_server(server_options());
  server->start(fake_handler());
  auto client = spawn_client(*server, {"--count", "0"});  // exchanges until killed
  ASSERT_TRUE(client->expect_line("running").has_value()) << client->stderr_text();  // mid-run
  const auto killed_at = std::chrono::steady_clock::now();
  client->kill(SIGKILL);
  const auto end = server->wait_for(5s);
  ASSERT_TRUE(end.has_value()) << "the server did not notice the client's death";
  EXPECT_LT(std::chrono::steady_clock::now() - killed_at, kNoticeWithin);
  EXPECT_EQ(end->end, SessionEnd::PeerLost) << end->message;
  EXPECT_GT(end->states, 0u);
  EXPECT_NE(end->message.find("closed the connection or died"), std::string::npos) << end->message;
  EXPECT_NE(end->message.find("(last seq " + std::to_string(end->last_seq)), std::string::npos) << end->message;
}

TEST_P(Fault, ClientKilledBeforeItsHelloIsNoSession) {
  // A client that connects and dies without a byte (or a port probe) is not a session:
  // the server keeps waiting and serves the next client.
  auto server = local_server(server_options());
  server->start(fake_handler());
  auto silent = spawn_client(*server, {"--behaviour", "silent"});  // connects, sends nothing
  ASSERT_TRUE(silent->expect_line("connected").has_value()) << silent->stderr_text();
  silent->kill(SIGKILL);
  ASSERT_TRUE(silent->wait(5s).has_value());
  EXPECT_FALSE(server->wait_for(200ms).has_value()) << "the server gave up on a client that never spoke";
  Client c = Client::connect(endpoint_of(*server), client_options());
  EXPECT_EQ(c.exchange(1, 0.0, fake_joints(1, 6)).seq, 1u);
  c.bye();
  const auto end = server->wait_for(5s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
}

TEST_P(Fault, ServerThatNeverAnswersTimesOut) {
  auto server = spawn_server({"--behaviour", "silent"});
  ClientOptions o = client_options();
  o.reply_timeout = 300ms;
  Client c = Client::connect(endpoint(), o);
  const Thrown t = thrown_by([&] { c.exchange(1, 0.0, fake_joints(1, 6)); });
  EXPECT_EQ(t.kind, Error::Kind::Timeout) << t.text;
  EXPECT_GE(t.after, 300ms);
  EXPECT_NE(t.text.find("no answer from the server"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("within 0.3 s while waiting for the PROBE of STATE seq 1"), std::string::npos) << t.text;
}

TEST_P(Fault, GarbageFromTheServer) {
  auto server = spawn_server({"--behaviour", "garbage"});
  const Thrown t = thrown_by([&] {
    Client c = Client::connect(endpoint(), client_options());
    c.exchange(1, 0.0, fake_joints(1, 6));
  });
  EXPECT_EQ(t.kind, Error::Kind::Malformed) << t.text;
  EXPECT_NE(t.text.find("frame starting with 47 41 52 42 ('GARB'), expected the magic"), std::string::npos) << t.text;
}

TEST_P(Fault, TruncatedFrameFromADyingServer) {
  auto server = spawn_server({"--behaviour", "truncate", "--after", "2"});
  Client c = Client::connect(endpoint(), client_options());
  c.exchange(1, 0.0, fake_joints(1, 6));
  c.exchange(2, 0.001, fake_joints(2, 6));
  const Thrown t = thrown_by([&] { c.exchange(3, 0.002, fake_joints(3, 6)); });
  EXPECT_EQ(t.kind, Error::Kind::PeerLost) << t.text;
  EXPECT_NE(t.text.find("end of stream after 28 of the 56 bytes of a PROBE frame"), std::string::npos) << t.text;
}

TEST_P(Fault, HugeLengthFromTheServer) {
  auto server = spawn_server({"--behaviour", "huge-length"});
  Client c = Client::connect(endpoint(), client_options());
  const Thrown t = thrown_by([&] { c.exchange(1, 0.0, fake_joints(1, 6)); });
  EXPECT_EQ(t.kind, Error::Kind::Malformed) << t.text;
  EXPECT_NE(t.text.find("byte "), std::string::npos);
  EXPECT_NE(t.text.find("PROBE payload length 4294967280, expected at most 1048576 bytes"), std::string::npos) << t.text;
}

TEST_P(Fault, WrongMagicAndVersionFromTheServer) {
  for (const char* b : {"bad-magic", "bad-version"}) {
    auto server = spawn_server({"--behaviour", b});
    Client c = Client::connect(endpoint(), client_options());
    const Thrown t = thrown_by([&] { c.exchange(1, 0.0, fake_joints(1, 6)); });
    EXPECT_EQ(t.kind, Error::Kind::Malformed) << t.text;
    EXPECT_NE(t.text.find(std::string(b) == "bad-magic" ? "expected the magic" : "protocol version 9, expected version 1 or 2"),
              std::string::npos)
        << t.text;
  }
}

TEST_P(Fault, ReplyWithTheWrongSeqOrTime) {
  {
    auto server = spawn_server({"--behaviour", "wrong-seq"});
    Client c = Client::connect(endpoint(), client_options());
    const Thrown t = thrown_by([&] { c.exchange(1, 0.0, fake_joints(1, 6)); });
    EXPECT_EQ(t.kind, Error::Kind::Malformed) << t.text;
    EXPECT_NE(t.text.find("a PROBE for seq 2 (t = 0 s), which awaits no answer"), std::string::npos) << t.text;
  }
  {
    auto server = spawn_server({"--behaviour", "wrong-time"});
    Client c = Client::connect(endpoint(), client_options());
    const Thrown t = thrown_by([&] { c.exchange(1, 0.25, fake_joints(1, 6)); });
    EXPECT_EQ(t.kind, Error::Kind::Malformed) << t.text;
    EXPECT_NE(t.text.find("stamped t = 1.25"), std::string::npos) << t.text;
  }
}

// A misbehaving client against the in-process server: the server reports and survives.
struct BadClientCase {
  const char* behaviour;
  SessionEnd end;
  const char* server_says;  // in the session summary
  const char* client_gets;  // what the raw client prints
};

TEST_P(Fault, MalformedFramesFromAClient) {
  const BadClientCase cases[] = {
      {"garbage", SessionEnd::ProtocolError, "frame starting with 47 45 54 20 ('GET ')", "got REJECT: "},
      {"bad-magic", SessionEnd::ProtocolError, "frame starting with 42 53 49 58 ('BSIX')", "got REJECT: "},
      {"bad-version", SessionEnd::ProtocolError, "protocol version 9, expected version 1 or 2", "got REJECT: "},
      {"huge-length", SessionEnd::ProtocolError, "HELLO payload length 4294967280", "got REJECT: "},
      {"truncate", SessionEnd::PeerLost, "end of stream after", ""},
      {"late-garbage", SessionEnd::ProtocolError, "frame starting with 47 45 54 20", "got ERROR: "},
      {"late-huge-length", SessionEnd::ProtocolError, "STATE payload length 4294967280", "got ERROR: "},
      {"late-truncate", SessionEnd::PeerLost, "of the 80 bytes of a STATE frame", ""},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.behaviour);
    // A bad first frame is a refused handshake (the server waits on); a later one ends
    // the session.
    const bool in_handshake = std::string(k.behaviour).rfind("late-", 0) != 0;
    Refusals refused;
    ServerOptions o = server_options();
    o.on_refused = refused.callback();
    auto server = local_server(o);
    server->start(fake_handler());
    auto client = spawn_client(*server, {"--behaviour", k.behaviour});
    const auto end = in_handshake ? refused.wait(1, 5s) : server->wait_for(5s);
    ASSERT_TRUE(end.has_value());
    EXPECT_EQ(end->end, k.end) << end->message;
    EXPECT_NE(end->message.find(k.server_says), std::string::npos) << end->message;
    if (k.client_gets[0] != '\0') {
      const auto line = client->expect_line(k.client_gets);
      ASSERT_TRUE(line.has_value()) << client->stderr_text();
      EXPECT_NE(line->find(k.server_says), std::string::npos) << "the client is told why: " << *line;
    }
  }
}

TEST_P(Fault, ClientThatNeverSendsHelloTimesOut) {
  if (!tcp()) {
    GTEST_SKIP() << "a FIFO writer that never writes is invisible to the reader (no event until "
                    "data or hang-up), so over pipes there is no handshake to time out";
  }
  Refusals refused;
  ServerOptions o = server_options();
  o.handshake_timeout = 300ms;
  o.on_refused = refused.callback();
  auto server = local_server(o);
  server->start(fake_handler());
  auto client = spawn_client(*server, {"--behaviour", "silent"});
  const auto end = refused.wait(1, 5s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::TimedOut) << end->message;
  EXPECT_NE(end->message.find("no HELLO from the client"), std::string::npos) << end->message;
}

TEST_P(Fault, ServerThatIsNotThere) {
  ClientOptions o = client_options();
  o.connect_timeout = 300ms;
  Endpoint where;
  if (tcp()) {
    // A port that was just free: bind it, note it, close it.
    boost::asio::io_context io;
    boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
    where = parse_endpoint("127.0.0.1:" + std::to_string(a.local_endpoint().port()));
  } else {
    where = parse_endpoint(name_);
  }
  const Thrown t = thrown_by([&] { Client::connect(where, o); });
  EXPECT_EQ(t.kind, Error::Kind::ConnectFailed) << t.text;
  EXPECT_GE(t.after, 250ms) << "it retries until the connect timeout";
  EXPECT_LT(t.after, 3s);
  EXPECT_NE(t.text.find(tcp() ? "Connection refused" : "does not exist"), std::string::npos) << t.text;
  EXPECT_NE(t.text.find("expected a visualizer"), std::string::npos) << t.text;
}

// The client retries a refused TCP connect every 20 ms until the connect timeout. On a
// slow machine the last retry can start just before the deadline and be cut off unanswered;
// the refusal the earlier attempts got must still be what the error says, never "no
// answer to the connection attempt". Sweeping the timeout over one retry period
// puts the deadline at every phase of the retry cycle.
TEST(TcpConnect, ARefusedPortIsReportedAsRefusedWhereverTheDeadlineFalls) {
  boost::asio::io_context io;
  std::uint16_t port = 0;
  {
    boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
    port = a.local_endpoint().port();
  }
  const Endpoint where = parse_endpoint("127.0.0.1:" + std::to_string(port));
  for (int ms = 60; ms <= 81; ++ms) {
    ClientOptions o;
    o.signals = {{"q1_rad", "rad"}};
    o.connect_timeout = std::chrono::milliseconds(ms);
    const Thrown t = thrown_by([&] { Client::connect(where, o); });
    EXPECT_EQ(t.kind, Error::Kind::ConnectFailed) << t.text;
    EXPECT_NE(t.text.find("Connection refused"), std::string::npos) << "timeout " << ms << " ms: " << t.text;
  }
}

INSTANTIATE_TEST_SUITE_P(Transports, Fault, ::testing::Values(false, true), transport_name);

}  // namespace
}  // namespace bondsim::ipc::testing
