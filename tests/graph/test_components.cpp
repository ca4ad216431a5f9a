// Components: ports, instances, nesting, parameter defaults and per-instance overrides,
// `--set` on nested paths, and how bonds merge when they cross a component port in
// either direction.  Checked by evaluating residuals at hand-derived points; tolerance
// 1e-12 (a few flops on O(10) numbers).
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::graph::LoadOptions;
using bondsim::graph::NodeKind;
using bondsim::testing::evaluate_at;
using bondsim::testing::Point;
using bondsim::testing::var;

constexpr double kTol = 1e-12;

const char* kTwoSprings = R"(
component Spring {
  parameter k = 10;
  port p;
  C c (k = k);
  bond p -> c;
}
component Mass {
  parameter m = 1;
  port p;
  I i (m);
  bond p -> i;
}
model two {
  Se F (e = 1);
  1 v;
  Mass body (m = 3);
  Spring s1;
  Spring s2 (k = 20);
  bond F -> v;
  bond v -> body.p;
  bond v -> s1.p;
  bond v -> s2;          // a one-port instance may be named alone
}
)";

TEST(Components, InstancesWithDefaultsAndOverrides) {
  const auto lm = load_model_text(kTwoSprings, "two.bgm", {});
  const auto& s = lm.system;
  EXPECT_EQ(s.parameters, (std::vector<std::string>{"body.m = 3", "s1.k = 10", "s2.k = 20"}));
  const double x1 = 0.1, x2 = -0.05, v = 0.7;
  const double a = (1.0 - 10 * x1 - 20 * x2) / 3.0;
  Point p;
  p.y = {{"F.e", 1},           {"F.f", v},           {"body.i.e", 3 * a}, {"body.i.f", v},
         {"s1.c.e", 10 * x1},  {"s1.c.f", v},        {"s2.c.e", 20 * x2}, {"s2.c.f", v},
         {"s1.c.q", x1},       {"s2.c.q", x2}};
  p.yp = {{"body.i.f", a}, {"s1.c.q", v}, {"s2.c.q", v}};
  for (const auto& [n, x] : p.y) p.yp.emplace(n, 0.0);
  const auto r = evaluate_at(s, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  EXPECT_EQ(s.vars.size(), s.eqs.size());
}

TEST(Components, GraphKeepsTheHierarchy) {
  const auto lm = load_model_text(kTwoSprings, "two.bgm", {});
  const auto& g = lm.graph;
  ASSERT_EQ(g.clusters.size(), 4u);
  EXPECT_EQ(g.clusters[0].path, "");
  EXPECT_EQ(g.clusters[0].component, "two");
  EXPECT_EQ(g.clusters[1].path, "body");
  EXPECT_EQ(g.clusters[1].component, "Mass");
  EXPECT_EQ(g.clusters[1].parent, 0);
  // Bonds through ports are merged: F->v, v->body.i, v->s1.c, v->s2.c.
  ASSERT_EQ(g.bonds.size(), 4u);
  for (const auto& b : g.bonds) {
    EXPECT_FALSE(b.a.power_in);
    EXPECT_TRUE(b.b.power_in);
  }
  int inertias = 0;
  for (const auto& n : g.nodes)
    if (n.kind == NodeKind::I) {
      ++inertias;
      EXPECT_EQ(n.path, "body.i");
      EXPECT_EQ(g.clusters[static_cast<std::size_t>(n.cluster)].path, "body");
    }
  EXPECT_EQ(inertias, 1);
}

// Inside, the bond points out of the resistor towards the port, against the outer
// bond: the merged bond keeps one flow and the resistor sees it with its own sign.
TEST(Components, InnerBondAgainstTheOuterBond) {
  const auto lm = load_model_text(R"(
component Weird { port p; R r (R = 2); bond r -> p; }
model m { Se src (e = 4); Weird w; bond src -> w.p; }
)", "m.bgm", {});
  Point p;
  p.y = {{"w.r.e", 4}, {"w.r.f", 2}};  // f = e / R, positive: power flows src -> r
  const auto r = evaluate_at(lm.system, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  Point wrong = p;
  wrong.y["w.r.f"] = -2;
  EXPECT_GT(evaluate_at(lm.system, wrong).max_abs, 1);
  ASSERT_EQ(lm.graph.bonds.size(), 1u);
  EXPECT_EQ(lm.graph.bonds[0].name, "w.r");
}

TEST(Components, NestedPassThroughPorts) {
  const auto lm = load_model_text(R"(
component Inner { parameter R = 5; port a; R r (R = R); bond a -> r; }
component Outer { parameter rr = 5; port b; Inner in1 (R = rr); bond b -> in1.a; }
model m { Se s (e = 10); Outer o; bond s -> o.b; }
)", "m.bgm", {});
  Point p;
  p.y = {{"o.in1.r.e", 10}, {"o.in1.r.f", 2}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  ASSERT_EQ(lm.graph.bonds.size(), 1u);
  EXPECT_EQ(lm.graph.clusters.size(), 3u);
  EXPECT_EQ(lm.graph.clusters[2].path, "o.in1");
}

TEST(Components, SetOverridesANestedParameter) {
  const std::string text = R"(
component Inner { parameter R = 5; port a; R r (R = R); bond a -> r; }
component Outer { parameter rr = 5; port b; Inner in1 (R = rr); bond b -> in1.a; }
model m { Se s (e = 10); Outer o; bond s -> o.b; }
)";
  LoadOptions opt;
  opt.parameter_overrides["o.rr"] = 2.5;  // flows down into o.in1.R
  auto lm = load_model_text(text, "m.bgm", opt);
  Point p;
  p.y = {{"o.in1.r.e", 10}, {"o.in1.r.f", 4}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  opt.parameter_overrides.clear();
  opt.parameter_overrides["o.in1.R"] = 1;  // the inner parameter itself wins
  lm = load_model_text(text, "m.bgm", opt);
  p.y["o.in1.r.f"] = 10;
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
}

// A component whose port is constrained by its own equation (BondSim's library style).
TEST(Components, EquationPortSeesPowerIntoTheComponent) {
  const std::string lib = "component Damper { parameter c = 2; port p; equation p.e = c * p.f; }\n";
  // Outer bond into the component.
  auto lm = load_model_text(lib + "model m { Se src (e = 4); Damper d; bond src -> d.p; }", "m.bgm", {});
  Point p;
  p.y = {{"d.p.e", 4}, {"d.p.f", 2}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  // Outer bond out of the component into a flow source: the port flow (into the
  // component) is minus the bond's flow.  Sf delivers 3 out of itself, against the
  // bond's arrow, so the bond flow is -3; the damper sees +3 flowing in: e = 6.
  lm = load_model_text(lib + "model m { Sf src (f = 3); Damper d; bond d.p -> src; }", "m.bgm", {});
  p.y = {{"d.p.e", 6}, {"d.p.f", -3}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  // The graph shows the component as one node holding its equations.
  bool found = false;
  for (const auto& n : lm.graph.nodes)
    if (n.kind == NodeKind::Equations) {
      found = true;
      EXPECT_EQ(n.path, "d");
      EXPECT_EQ(n.ports, (std::vector<std::string>{"p"}));
    }
  EXPECT_TRUE(found);
}

TEST(Components, PortDeclaredOutReversesTheReferenceDirection) {
  // A source-like component: its port's reference power direction is outwards.
  const auto lm = load_model_text(R"(
component Pump { port p out; equation p.f = 3; }
model m { Pump q; R load (R = 2); bond q.p -> load; }
)", "m.bgm", {});
  Point p;
  p.y = {{"q.p.e", 6}, {"q.p.f", 3}};  // a component port names the bond
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
}

TEST(Components, SignalInputsAndSignalsAcrossInstances) {
  const auto lm = load_model_text(R"(
component Motor {
  parameter kt = 0.5;
  input current;
  port shaft out;
  Se torque (e = kt * current);
  bond torque -> shaft;
  signal speed = torque.f;
}
model m {
  signal i = 2 * t;
  Motor mot (current = i);
  R friction (R = 0.1);
  bond mot.shaft -> friction;
  output speed_radps = mot.speed;
}
)", "m.bgm", {});
  Point p;
  p.t = 3;  // current 6 A, torque 3 N m, speed 30 rad/s
  p.y = {{"friction.e", 3}, {"friction.f", 30}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  EXPECT_DOUBLE_EQ(bondsim::testing::output_at(lm.system, "speed_radps", p), 30);
}

TEST(Components, OutputsOfComponentsArePrefixedWithTheirPath) {
  const auto lm = load_model_text(R"(
component Probe { port p; R r (R = 1); bond p -> r; output flow_mps = r.f; }
model m { Se s (e = 1); Probe a; bond s -> a; }
)", "m.bgm", {});
  ASSERT_EQ(lm.system.outputs.size(), 1u);
  EXPECT_EQ(lm.system.outputs[0].column, "a.flow_mps");
}

}  // namespace
