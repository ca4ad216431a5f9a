// Sessions between two processes over pipes and TCP: lock-step sequence/time matching,
// streaming with late replies, persistence, the handshake's mismatches on both sides,
// a failing handler, stop(), and one client at a time.
#include <gtest/gtest.h>

#include <future>

#include "ipc/protocol/error.h"
#include "two_process.h"

namespace bondsim::ipc::testing {
namespace {

class Session : public TwoProcess {};

template <class F>
Error::Kind kind_of(F&& f, std::string* text = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (text) *text = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "no ipc::Error thrown";
  return Error::Kind::Usage;
}

TEST_P(Session, LockStepRepliesCarryTheSentSeqAndTime) {
  auto server = spawn_server();
  Client c = Client::connect(endpoint(), client_options());
  EXPECT_EQ(c.welcome().joint_units.size(), 6u);
  EXPECT_EQ(c.welcome().probes, std::vector<std::string>{"Point1"});
  for (std::uint64_t seq = 1; seq <= 300; ++seq) {
    const auto q = fake_joints(seq, 6);
    const ProbeReply r = c.exchange(seq, fake_time(seq), q);
    // Exact: the reply is the fake scene's function of exactly what we sent (fake_scene.h).
    ASSERT_EQ(r, fake_probes(State{seq, fake_time(seq), q}, 1)) << "seq " << seq;
  }
  c.bye();
  const auto status = server->wait();
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << server->stderr_text();
  EXPECT_NE(server->stderr_text().find("said BYE after 300 STATEs"), std::string::npos) << server->stderr_text();
}

TEST_P(Session, StreamingMatchesLateRepliesBySeq) {
  auto server = spawn_server();
  ClientOptions o = client_options();
  o.window = 16;
  Client c = Client::connect(endpoint(), o);
  std::vector<ProbeReply> got;
  std::size_t max_in_flight = 0;
  for (std::uint64_t seq = 1; seq <= 500; ++seq) {
    c.send_state(seq, fake_time(seq), fake_joints(seq, 6));
    max_in_flight = std::max(max_in_flight, c.in_flight());
    for (auto& r : c.poll_replies()) got.push_back(std::move(r));
  }
  for (auto& r : c.wait_replies()) got.push_back(std::move(r));
  EXPECT_EQ(c.in_flight(), 0u);
  EXPECT_LE(max_in_flight, 16u) << "the window bounds what is in flight";
  ASSERT_EQ(got.size(), 500u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    const std::uint64_t seq = i + 1;
    ASSERT_EQ(got[i], fake_probes(State{seq, fake_time(seq), fake_joints(seq, 6)}, 1)) << "seq " << seq;
  }
  c.bye();
  const auto status = server->wait();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 0) << server->stderr_text();
}

TEST_P(Session, ByeCollectsRepliesStillInFlight) {
  auto server = spawn_server();
  Client c = Client::connect(endpoint(), client_options());
  for (std::uint64_t seq = 1; seq <= 20; ++seq) c.send_state(seq, fake_time(seq), fake_joints(seq, 6));
  c.bye();
  EXPECT_EQ(c.poll_replies().size(), 20u);
}

TEST_P(Session, ClientRejectedForSignalCountOnBothSides) {
  auto server = spawn_server();
  std::string text;
  EXPECT_EQ(kind_of([&] { Client::connect(endpoint(), client_options(5)); }, &text), Error::Kind::Rejected);
  EXPECT_NE(text.find("rejected the handshake: the client sends 5 signals"), std::string::npos) << text;
  EXPECT_NE(text.find("expected 6, one per joint of 'fake visualizer'"), std::string::npos) << text;
  // A refused handshake is not the session: the server (not persistent) waits on for a
  // client that fits, serves it and exits with its BYE.
  Client c = Client::connect(endpoint(), client_options());
  EXPECT_EQ(c.exchange(1, 0.0, fake_joints(1, 6)).points.size(), 1u);
  c.bye();
  const auto status = server->wait();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(WEXITSTATUS(*status), 0) << server->stderr_text();
  EXPECT_NE(server->stderr_text().find("rejected the client"), std::string::npos) << server->stderr_text();
  EXPECT_NE(server->stderr_text().find("the client sends 5 signals"), std::string::npos);
}

TEST_P(Session, ClientRejectedForUnitsAndMissingProbe) {
  auto server = spawn_server({"--persist"});
  ClientOptions o = client_options();
  o.signals[2] = {"q3_deg", "deg"};
  std::string text;
  EXPECT_EQ(kind_of([&] { Client::connect(endpoint(), o); }, &text), Error::Kind::Rejected);
  EXPECT_NE(text.find("signal 3 'q3_deg' is in 'deg', expected 'rad'"), std::string::npos) << text;
  o = client_options();
  o.probes = {"Point1", "Elbow"};
  EXPECT_EQ(kind_of([&] { Client::connect(endpoint(), o); }, &text), Error::Kind::Rejected);
  EXPECT_NE(text.find("probe 'Elbow' is not served"), std::string::npos) << text;
  // The persistent server is still there for a client that fits.
  Client c = Client::connect(endpoint(), client_options());
  EXPECT_EQ(c.exchange(1, 0.0, fake_joints(1, 6)).points.size(), 1u);
}

TEST_P(Session, ClientRefusesAWelcomeThatDoesNotFit) {
  auto server = spawn_server({"--behaviour", "bad-welcome"});
  std::string text;
  EXPECT_EQ(kind_of([&] { Client::connect(endpoint(), client_options()); }, &text), Error::Kind::Rejected);
  EXPECT_NE(text.find("does not fit: signal 1 'q1_rad' is in 'rad', expected 'mm'"), std::string::npos) << text;
  // ... and tells the server why.
  const auto line = server->expect_line("got ERROR: ");
  ASSERT_TRUE(line.has_value()) << server->stderr_text();
  EXPECT_NE(line->find("the client refuses the WELCOME"), std::string::npos) << *line;
}

TEST_P(Session, PersistentServerServesClientsOneAfterAnother) {
  // Back to back: each client connects while the server may still be closing the last
  // session (over pipes, that is what the per-session FIFO pair is for).
  auto server = spawn_server({"--persist"});
  for (int round = 0; round < 20; ++round) {
    Client c = Client::connect(endpoint(), client_options());
    for (std::uint64_t seq = 1; seq <= 5; ++seq) {
      ASSERT_EQ(c.exchange(seq, fake_time(seq), fake_joints(seq, 6)),
                fake_probes(State{seq, fake_time(seq), fake_joints(seq, 6)}, 1));
    }
    c.bye();
  }
}

TEST_P(Session, HandlerFailureReachesTheClient) {
  auto server = spawn_server({"--behaviour", "handler-throws", "--after", "3"});
  Client c = Client::connect(endpoint(), client_options());
  for (std::uint64_t seq = 1; seq <= 3; ++seq) c.exchange(seq, fake_time(seq), fake_joints(seq, 6));
  std::string text;
  EXPECT_EQ(kind_of([&] { c.exchange(4, fake_time(4), fake_joints(4, 6)); }, &text), Error::Kind::PeerError);
  EXPECT_NE(text.find("the visualizer failed on STATE seq 4"), std::string::npos) << text;
  EXPECT_NE(text.find("the scene cannot be posed"), std::string::npos) << text;
  // The failure sticks: the session is over.
  EXPECT_EQ(kind_of([&] { c.exchange(5, fake_time(5), fake_joints(5, 6)); }), Error::Kind::PeerError);
}

TEST_P(Session, InProcessServerAnswersAChildClient) {
  auto server = local_server(server_options());
  server->start(fake_handler());
  auto client = spawn_client(*server, {"--count", "200"});
  const auto end = server->wait_for(std::chrono::seconds(20));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
  EXPECT_EQ(end->states, 200u);
  EXPECT_EQ(end->last_seq, 200u);
  EXPECT_TRUE(client->expect_line("ok 200").has_value()) << client->stderr_text();
}

TEST_P(Session, StreamingChildClient) {
  auto server = local_server(server_options());
  server->start(fake_handler());
  auto client = spawn_client(*server, {"--count", "400", "--stream"});
  EXPECT_TRUE(client->expect_line("ok 400").has_value()) << client->stderr_text();
  const auto end = server->wait_for(std::chrono::seconds(20));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
}

TEST_P(Session, StopEndsTheSessionWithBye) {
  auto server = local_server(server_options());
  server->start(fake_handler());
  Client c = Client::connect(endpoint_of(*server), client_options());
  c.exchange(1, 0.0, fake_joints(1, 6));
  server->stop();
  const auto end = server->wait_for(std::chrono::seconds(5));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Stopped);
  std::string text;
  EXPECT_EQ(kind_of([&] { c.exchange(2, 0.001, fake_joints(2, 6)); }, &text), Error::Kind::Closed);
  EXPECT_NE(text.find("ended the session (BYE)"), std::string::npos) << text;
}

TEST_P(Session, StopWithoutAnyClient) {
  auto server = local_server(server_options());
  server->start(fake_handler());
  server->stop();
  const auto end = server->wait_for(std::chrono::seconds(5));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Stopped);
  EXPECT_NE(end->message.find("stopped before any client connected"), std::string::npos);
}

TEST_P(Session, UsageErrorsAreCaughtBeforeSending) {
  auto server = spawn_server();
  Client c = Client::connect(endpoint(), client_options());
  c.exchange(5, 0.0, fake_joints(5, 6));
  EXPECT_EQ(kind_of([&] { c.exchange(5, 0.0, fake_joints(5, 6)); }), Error::Kind::Usage);
  EXPECT_EQ(kind_of([&] { c.exchange(6, 0.0, fake_joints(6, 5)); }), Error::Kind::Usage);
  // A usage error does not end the session.
  EXPECT_EQ(c.exchange(6, 0.0, fake_joints(6, 6)).seq, 6u);
  EXPECT_EQ(c.probe_index("Point1"), 0u);
  EXPECT_EQ(kind_of([&] { c.probe_index("Nope"); }), Error::Kind::Usage);
}

INSTANTIATE_TEST_SUITE_P(Transports, Session, ::testing::Values(false, true), transport_name);

}  // namespace
}  // namespace bondsim::ipc::testing
