// The handshake rules (pure): what the server accepts and why it rejects, and the
// client's own check of the WELCOME.
#include <gtest/gtest.h>

#include "ipc/protocol/handshake.h"

namespace bondsim::ipc {
namespace {

ServerOffer robot() {
  return {{"rad", "rad", "rad", "rad", "rad", "rad"}, {"Point1"}, "", "ABB_IRB1600_12"};
}

Hello six_angles() {
  Hello h;
  for (int i = 1; i <= 6; ++i) h.signals.push_back({"q" + std::to_string(i) + "_rad", "rad"});
  h.probes = {"Point1"};
  return h;
}

TEST(Handshake, MatchingHelloIsAccepted) {
  EXPECT_EQ(check_hello(six_angles(), robot()), std::nullopt);
  Hello no_probes = six_angles();
  no_probes.probes.clear();  // a client may want none of the probes
  EXPECT_EQ(check_hello(no_probes, robot()), std::nullopt);
}

TEST(Handshake, SignalCountMismatch) {
  Hello h = six_angles();
  h.signals.pop_back();
  EXPECT_EQ(check_hello(h, robot()),
            "the client sends 5 signals (q1_rad, q2_rad, q3_rad, q4_rad, q5_rad), expected 6, "
            "one per joint of 'ABB_IRB1600_12'");
}

TEST(Handshake, UnitMismatch) {
  Hello h = six_angles();
  h.signals[1] = {"q2_deg", "deg"};
  EXPECT_EQ(check_hello(h, robot()),
            "signal 2 'q2_deg' is in 'deg', expected 'rad' (joint 2 of 'ABB_IRB1600_12')");
}

TEST(Handshake, MissingProbe) {
  Hello h = six_angles();
  h.probes = {"Point1", "Tip"};
  EXPECT_EQ(check_hello(h, robot()),
            "probe 'Tip' is not served by 'ABB_IRB1600_12', expected one of: Point1");
}

TEST(Handshake, BadSignalNames) {
  Hello h = six_angles();
  h.signals[3].name = "";
  EXPECT_EQ(check_hello(h, robot()), "signal 4 has an empty name");
  h.signals[3].name = "q1_rad";
  EXPECT_EQ(check_hello(h, robot()), "signal name 'q1_rad' appears twice");
}

TEST(Handshake, Token) {
  ServerOffer o = robot();
  o.token = "correct horse";
  Hello h = six_angles();
  EXPECT_NE(check_hello(h, o)->find("requires a token"), std::string::npos);
  h.token = "correct horsE";
  EXPECT_NE(check_hello(h, o)->find("does not match"), std::string::npos);
  h.token = "correct horse";
  EXPECT_EQ(check_hello(h, o), std::nullopt);
  // The token is checked first: a stranger learns nothing about the scene.
  h.token = "wrong";
  h.signals.clear();
  EXPECT_NE(check_hello(h, o)->find("token"), std::string::npos);
}

TEST(Handshake, TokensEqual) {
  EXPECT_TRUE(tokens_equal("", ""));
  EXPECT_TRUE(tokens_equal("abc", "abc"));
  EXPECT_FALSE(tokens_equal("abc", "abd"));
  EXPECT_FALSE(tokens_equal("abc", "ab"));
}

TEST(Handshake, ClientChecksTheWelcome) {
  const Hello h = six_angles();
  EXPECT_EQ(check_welcome(welcome_for(robot()), h), std::nullopt);
  Welcome w = welcome_for(robot());
  w.joint_units[5] = "mm";
  EXPECT_EQ(check_welcome(w, h),
            "signal 6 'q6_rad' is in 'rad', expected 'mm' (joint 6 of 'ABB_IRB1600_12')");
  w = welcome_for(robot());
  w.probes = {"Other"};
  EXPECT_EQ(check_welcome(w, h), "probe 'Point1' is not served by 'ABB_IRB1600_12', expected one of: Other");
}

ServerOffer robot_with_contacts() {
  ServerOffer o = robot();
  o.contacts = {"Tip", "Gripper", "Base"};
  return o;
}

TEST(Handshake, ContactPairsAreGrantedInHelloOrder) {
  Hello h = six_angles();
  h.contacts = {"Base", "Tip"};
  const ServerOffer o = robot_with_contacts();
  EXPECT_EQ(check_hello(h, o), std::nullopt);
  EXPECT_EQ(requested_pairs(h, o), (std::vector<std::size_t>{2, 0}));
  const Welcome w = welcome_for(o, h);
  EXPECT_EQ(w.contacts, h.contacts);
  EXPECT_EQ(check_welcome(w, h), std::nullopt);
  // A client that asks for none gets the version-1 WELCOME it always got.
  EXPECT_EQ(welcome_for(o, six_angles()), welcome_for(robot()));
  EXPECT_TRUE(requested_pairs(six_angles(), o).empty());
}

TEST(Handshake, UnknownContactPairIsNamed) {
  Hello h = six_angles();
  h.contacts = {"Tip", "Tap"};
  EXPECT_EQ(check_hello(h, robot_with_contacts()),
            "contact pair 'Tap' is not declared by 'ABB_IRB1600_12', expected one of: Tip, Gripper, Base");
  EXPECT_EQ(check_hello(h, robot()),
            "contact pair 'Tip' is not declared by 'ABB_IRB1600_12', expected one of: (none)");
  h.contacts = {"Tip", "Tip"};
  EXPECT_EQ(check_hello(h, robot_with_contacts()), "contact pair 'Tip' is asked for twice");
  // Signals and probes are checked first, as before.
  h.signals.pop_back();
  EXPECT_NE(check_hello(h, robot_with_contacts())->find("signals"), std::string::npos);
}

TEST(Handshake, ClientChecksTheGrantedPairs) {
  Hello h = six_angles();
  h.contacts = {"Tip", "Base"};
  Welcome w = welcome_for(robot_with_contacts(), h);
  w.contacts = {"Base", "Tip"};
  EXPECT_EQ(check_welcome(w, h),
            "'ABB_IRB1600_12' grants the contact pairs Base, Tip, expected those asked for: Tip, Base");
  w.contacts.clear();  // a version-1 server's WELCOME
  EXPECT_EQ(check_welcome(w, h),
            "'ABB_IRB1600_12' grants the contact pairs (none), expected those asked for: Tip, Base");
}

}  // namespace
}  // namespace bondsim::ipc
