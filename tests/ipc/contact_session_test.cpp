// Sessions with contact pairs over pipes and TCP: the client asks for pairs in HELLO,
// the server's handler is told which (in HELLO order) and every PROBE carries their
// points; an unknown pair is refused on both sides with its name; a client that asks
// for none has the version-1 session it always had; a handler that answers the wrong
// pairs ends the session on both sides.
#include <gtest/gtest.h>

#include "ipc/protocol/error.h"
#include "refusals.h"
#include "two_process.h"

namespace bondsim::ipc::testing {
namespace {

class ContactSession : public TwoProcess {
 protected:
  ServerOptions contact_server_options() {
    ServerOptions o = server_options();
    o.offer.contacts = {"Tip", "Box", "Wall"};
    return o;
  }

  // Pair `index` of the offer at state `s`: `index + 1` points that are exact functions
  // of the state (dyadic values, as fake_scene.h), so the client can check them bit for bit.
  static PairContacts fake_pair(const State& s, std::size_t index) {
    PairContacts pair;
    for (std::size_t k = 0; k <= index; ++k) {
      const double d = s.values[0] + static_cast<double>(k);
      pair.push_back({d, {s.t, static_cast<double>(index), 0.0}, {s.t, static_cast<double>(index), d},
                      {0.0, 0.0, 1.0}});
    }
    return pair;
  }

  Server::ContactHandler contact_handler() {
    return [this](const State& s, std::span<const std::size_t> pairs) {
      seen_pairs_.assign(pairs.begin(), pairs.end());
      ProbeReply r = fake_probes(s, 1);
      for (std::size_t p : pairs) r.contacts.push_back(fake_pair(s, p));
      return r;
    };
  }

  std::vector<std::size_t> seen_pairs_;  // written by the server thread, read after wait()
};

template <class F>
std::string error_text(F&& f, Error::Kind expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no ipc::Error thrown";
  return {};
}

TEST_P(ContactSession, RepliesCarryTheRequestedPairsInHelloOrder) {
  auto server = local_server(contact_server_options());
  server->start(contact_handler());
  ClientOptions o = client_options();
  o.contacts = {"Wall", "Tip"};
  Client c = Client::connect(endpoint_of(*server), o);
  EXPECT_EQ(c.welcome().contacts, o.contacts);
  EXPECT_EQ(c.contact_index("Wall"), 0u);
  EXPECT_EQ(c.contact_index("Tip"), 1u);
  EXPECT_THROW(c.contact_index("Box"), Error) << "offered but not asked for";
  for (std::uint64_t seq = 1; seq <= 50; ++seq) {
    const State s{seq, fake_time(seq), fake_joints(seq, 6)};
    const ProbeReply r = c.exchange(seq, s.t, s.values);
    ASSERT_EQ(r.points, fake_probes(s, 1).points);
    ASSERT_EQ(r.contacts.size(), 2u);
    ASSERT_EQ(r.contacts[0], fake_pair(s, 2)) << "Wall is pair 2 of the offer, 3 points";
    ASSERT_EQ(r.contacts[1], fake_pair(s, 0)) << "Tip is pair 0 of the offer, 1 point";
  }
  c.bye();
  const auto end = server->wait_for(std::chrono::seconds(10));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Bye) << end->message;
  EXPECT_EQ(seen_pairs_, (std::vector<std::size_t>{2, 0}));
}

TEST_P(ContactSession, StreamedRepliesCarryContactsToo) {
  auto server = local_server(contact_server_options());
  server->start(contact_handler());
  ClientOptions o = client_options();
  o.contacts = {"Box"};
  o.window = 8;
  Client c = Client::connect(endpoint_of(*server), o);
  std::vector<ProbeReply> got;
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    c.send_state(seq, fake_time(seq), fake_joints(seq, 6));
    for (auto& r : c.poll_replies()) got.push_back(std::move(r));
  }
  for (auto& r : c.wait_replies()) got.push_back(std::move(r));
  ASSERT_EQ(got.size(), 100u);
  for (const ProbeReply& r : got) {
    ASSERT_EQ(r.contacts, (std::vector<PairContacts>{fake_pair(State{r.seq, r.t, fake_joints(r.seq, 6)}, 1)}));
  }
  c.bye();
}

TEST_P(ContactSession, ClientWithoutPairsHasAVersionOneSession) {
  auto server = local_server(contact_server_options());
  server->start(contact_handler());
  Client c = Client::connect(endpoint_of(*server), client_options());
  EXPECT_TRUE(c.welcome().contacts.empty());
  const State s{1, fake_time(1), fake_joints(1, 6)};
  EXPECT_EQ(c.exchange(1, s.t, s.values), fake_probes(s, 1));
  c.bye();
  ASSERT_TRUE(server->wait_for(std::chrono::seconds(10)).has_value());
  EXPECT_TRUE(seen_pairs_.empty());
}

TEST_P(ContactSession, UnknownPairIsRejectedByNameOnBothSides) {
  Refusals refused;
  ServerOptions so = contact_server_options();
  so.on_refused = refused.callback();
  auto server = local_server(so);
  server->start(contact_handler());
  ClientOptions o = client_options();
  o.contacts = {"Tip", "Floor"};
  const std::string text = error_text([&] { Client::connect(endpoint_of(*server), o); }, Error::Kind::Rejected);
  EXPECT_NE(text.find("rejected the handshake: contact pair 'Floor' is not declared by 'in-test visualizer', "
                      "expected one of: Tip, Box, Wall"),
            std::string::npos)
      << text;
  const auto end = refused.wait(1);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::Rejected);
  EXPECT_NE(end->message.find("contact pair 'Floor' is not declared"), std::string::npos) << end->message;
}

TEST_P(ContactSession, ServerProcessWithoutPairsRejectsAClientThatAsks) {
  // ipc_test_peer offers no contact pairs, as a scene without Contact statements.
  auto server = spawn_server();
  ClientOptions o = client_options();
  o.contacts = {"Tip"};
  const std::string text = error_text([&] { Client::connect(endpoint(), o); }, Error::Kind::Rejected);
  EXPECT_NE(text.find("contact pair 'Tip' is not declared by 'fake visualizer', expected one of: (none)"),
            std::string::npos)
      << text;
  // Refused, not served: the server waits on; the test's end kills it.
  Client c = Client::connect(endpoint(), client_options());
  c.bye();
  const auto status = server->wait();
  ASSERT_TRUE(status.has_value());
  EXPECT_NE(server->stderr_text().find("contact pair 'Tip' is not declared"), std::string::npos)
      << server->stderr_text();
}

TEST_P(ContactSession, HandlerAnsweringTheWrongPairsEndsTheSession) {
  auto server = local_server(contact_server_options());
  server->start([](const State& s, std::span<const std::size_t>) {
    ProbeReply r = fake_probes(s, 1);
    if (s.seq == 3) r.contacts.emplace_back();  // a pair with no point
    else r.contacts.push_back({ContactPoint{}});
    return r;
  });
  ClientOptions o = client_options();
  o.contacts = {"Tip"};
  Client c = Client::connect(endpoint_of(*server), o);
  EXPECT_EQ(c.exchange(1, fake_time(1), fake_joints(1, 6)).contacts.size(), 1u);
  EXPECT_EQ(c.exchange(2, fake_time(2), fake_joints(2, 6)).contacts[0].size(), 1u);
  const std::string text =
      error_text([&] { c.exchange(3, fake_time(3), fake_joints(3, 6)); }, Error::Kind::PeerError);
  EXPECT_NE(text.find("computed 0 points for contact pair 'Tip' for STATE seq 3"), std::string::npos) << text;
  const auto end = server->wait_for(std::chrono::seconds(10));
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->end, SessionEnd::HandlerFailed) << end->message;
}

TEST_P(ContactSession, ClientRefusesAProbeWithoutThePairs) {
  // A server process that grants the pair, answers two STATEs with it, then sends a
  // version-1 PROBE.
  auto server = spawn_server({"--behaviour", "no-contacts", "--after", "2"});
  ClientOptions o = client_options();
  o.contacts = {"Tip"};
  Client c = Client::connect(endpoint(), o);
  EXPECT_EQ(c.exchange(1, fake_time(1), fake_joints(1, 6)).contacts.size(), 1u);
  EXPECT_EQ(c.exchange(2, fake_time(2), fake_joints(2, 6)).contacts.size(), 1u);
  const std::string text =
      error_text([&] { c.exchange(3, fake_time(3), fake_joints(3, 6)); }, Error::Kind::Malformed);
  EXPECT_NE(text.find("a PROBE with 0 contact pairs, expected 1 (one per contact pair of the WELCOME)"),
            std::string::npos)
      << text;
}

INSTANTIATE_TEST_SUITE_P(Transports, ContactSession, ::testing::Values(false, true), transport_name);

}  // namespace
}  // namespace bondsim::ipc::testing
