// Physical domains: a domain declared on an element, junction or port spreads along
// bonds and through junctions and gives bond variables and states their units; it does
// not cross a TF or GY unless declared there; two domains meeting is an error.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::testing::var;

TEST(Domains, UnitsSpreadThroughJunctionsAndStopAtGyrators) {
  const auto lm = load_model_text(R"(
component Shaft { port p "rotation"; I rotor (0.01); bond p -> rotor; }
model motor {
  Se u (e = 12, domain = "electrical");
  1 current;
  R coil (2);
  I winding (1e-3);
  GY k (r = 0.1, domain2 = "rotation");
  1 speed;
  C spring (k = 5);
  Shaft shaft;
  0 pressure (domain = "hydraulic");
  Sf pump (f = 1e-3);
  C tank (1e-6);
  bond u -> current -> coil;
  bond current -> winding;
  bond current -> k -> speed -> spring;
  bond speed -> shaft;
  bond pump -> pressure -> tank;
}
)", "m.bgm", {});
  const auto& s = lm.system;
  EXPECT_EQ(var(s, "u.e").unit, "V");
  EXPECT_EQ(var(s, "coil.f").unit, "A");
  EXPECT_EQ(var(s, "winding.f").unit, "A");
  EXPECT_EQ(var(s, "k.p1.e").unit, "V");
  EXPECT_EQ(var(s, "k.p2.e").unit, "N*m");
  EXPECT_EQ(var(s, "spring.f").unit, "rad/s");
  EXPECT_EQ(var(s, "spring.q").unit, "rad");
  EXPECT_EQ(var(s, "shaft.rotor.e").unit, "N*m");
  EXPECT_EQ(var(s, "tank.e").unit, "Pa");
  EXPECT_EQ(var(s, "tank.q").unit, "m^3");
  EXPECT_EQ(var(s, "pump.f").unit, "m^3/s");
}

TEST(Domains, UndeclaredStaysWithoutUnitAndTfDoesNotCarryIt) {
  const auto lm = load_model_text(R"(
model m {
  Se s (e = 1, domain = "translation");
  TF lever (2);
  R r (1);
  bond s -> lever -> r;
}
)", "m.bgm", {});
  EXPECT_EQ(var(lm.system, "lever.p1.e").unit, "N");
  EXPECT_EQ(var(lm.system, "r.e").unit, "");
}

TEST(Domains, MomentumUnitOfAnInertiaWithMomentumState) {
  const auto lm = load_model_text(R"(
model m {
  Se s (e = 1, domain = "translation");
  I body (f = body.p / 2);
  bond s -> body;
}
)", "m.bgm", {});
  EXPECT_EQ(var(lm.system, "body.p").unit, "N*s");
}

TEST(Domains, Errors) {
  auto error = [](const std::string& text) {
    try {
      load_model_text(text, "d.bgm", {});
    } catch (const bondsim::SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("model m {\n  Se s (e = 1, domain = \"rotation\");\n  R r (1, domain = \"translation\");\n  bond s -> r;\n}")
                .rfind("d.bgm:4:13: error: found a bond joining domains rotation and translation (at 'r'), expected one "
                       "domain (a TF or GY joins two)", 0),
            0u);
  EXPECT_EQ(error("model m {\n  Se s (e = 1, domain = \"magnetic\");\n  R r (1);\n  bond s -> r;\n}")
                .rfind("d.bgm:2:25: error: found \"magnetic\" as the domain of s, expected one of: translation, rotation", 0),
            0u);
  EXPECT_NE(error("component P { port p \"spin\"; R r (1); bond p -> r; }\nmodel m { Se s (e = 1); P x; bond s -> x; }")
                .find("d.bgm:1:20: error: found unknown domain \"spin\" for port x.p"),
            std::string::npos);
}

}  // namespace
