// Elaboration of scalar bond graphs: each element's constitutive relation and each
// junction's balance, checked by evaluating the generated residuals at a point built
// from the hand-derived physics (all residuals vanish) and at perturbed points (some
// residual does not).  Tolerance 1e-12: the residuals are a few flops on O(1..100)
// numbers, so exact up to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::graph::LoadOptions;
using bondsim::testing::evaluate_at;
using bondsim::testing::Point;
using bondsim::testing::var;

constexpr double kTol = 1e-12;

const char* kMassSpringDamper = R"(
// A forced mass-spring-damper: one 1-junction (common velocity).
model msd {
  parameter m = 2.0;
  parameter k = 50;
  parameter c = 3;
  Se force (e = 10 * sin(t));
  1 v;
  I mass (m, f0 = 0.5);
  C spring (k = k, q0 = 0.1);
  R damper (c);
  bond force -> v;
  bond v -> mass;
  bond v -> spring;
  bond v -> damper;
  output x_m = spring.q;
  output v_mps = mass.f;
  run (t_end = 10, output_interval = 0.01, rtol = 1e-8, atol = 1e-10);
}
)";

Point msd_point(double t, double x, double v, double m, double k, double c) {
  Point p;
  p.t = t;
  const double F = 10 * std::sin(t);
  const double acc = (F - k * x - c * v) / m;
  p.y = {{"force.e", F},        {"force.f", v},   {"mass.e", m * acc}, {"mass.f", v},
         {"spring.e", k * x},   {"spring.f", v},  {"damper.e", c * v}, {"damper.f", v},
         {"spring.q", x}};
  p.yp = {{"mass.f", acc}, {"spring.q", v}, {"force.e", 0}, {"force.f", 0}, {"mass.e", 0},
          {"spring.e", 0}, {"spring.f", 0}, {"damper.e", 0}, {"damper.f", 0}};
  return p;
}

TEST(ScalarElements, MassSpringDamperEquationsHoldAtThePhysicalPoint) {
  const auto lm = load_model_text(kMassSpringDamper, "msd.bgm", {});
  const auto& s = lm.system;
  EXPECT_EQ(s.name, "msd");
  EXPECT_EQ(s.vars.size(), 9u);
  EXPECT_EQ(s.eqs.size(), 9u);
  const auto r = evaluate_at(s, msd_point(0.7, 0.03, -0.4, 2.0, 50, 3));
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  EXPECT_DOUBLE_EQ(bondsim::testing::output_at(s, "x_m", msd_point(0.7, 0.03, -0.4, 2, 50, 3)), 0.03);
}

TEST(ScalarElements, MassSpringDamperEquationsFailAwayFromThePhysics) {
  const auto lm = load_model_text(kMassSpringDamper, "msd.bgm", {});
  const Point good = msd_point(0.7, 0.03, -0.4, 2.0, 50, 3);
  // Each perturbation breaks one relation: Newton's law, Hooke's law, the damper,
  // the common flow, the source.
  for (const auto& [name, is_rate] : std::vector<std::pair<std::string, bool>>{
           {"mass.f", true}, {"spring.e", false}, {"damper.e", false}, {"spring.f", false},
           {"force.e", false}, {"spring.q", true}}) {
    Point p = good;
    (is_rate ? p.yp : p.y)[name] += 0.25;
    EXPECT_GT(evaluate_at(lm.system, p).max_abs, 0.1) << "perturbing " << name;
  }
}

TEST(ScalarElements, InitialValuesAndRunDefaults) {
  const auto lm = load_model_text(kMassSpringDamper, "msd.bgm", {});
  const auto& s = lm.system;
  EXPECT_TRUE(var(s, "mass.f").start_fixed);
  EXPECT_DOUBLE_EQ(var(s, "mass.f").start, 0.5);
  EXPECT_TRUE(var(s, "spring.q").start_fixed);
  EXPECT_DOUBLE_EQ(var(s, "spring.q").start, 0.1);
  EXPECT_FALSE(var(s, "spring.e").start_fixed);
  EXPECT_EQ(s.defaults.t_end, 10.0);
  EXPECT_EQ(s.defaults.output_interval, 0.01);
  EXPECT_EQ(s.defaults.rtol, 1e-8);
  EXPECT_EQ(s.defaults.atol, 1e-10);
  EXPECT_FALSE(s.defaults.max_step.has_value());
  ASSERT_EQ(s.outputs.size(), 2u);
  EXPECT_EQ(s.outputs[0].column, "x_m");
  EXPECT_EQ(s.outputs[1].column, "v_mps");
  EXPECT_EQ(s.parameters, (std::vector<std::string>{"m = 2", "k = 50", "c = 3"}));
}

TEST(ScalarElements, ParameterOverrideFromTheCommandLine) {
  LoadOptions opt;
  opt.parameter_overrides["k"] = 80;
  const auto lm = load_model_text(kMassSpringDamper, "msd.bgm", opt);
  const auto r = evaluate_at(lm.system, msd_point(0.2, 0.05, 0.3, 2.0, 80, 3));
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  EXPECT_GT(evaluate_at(lm.system, msd_point(0.2, 0.05, 0.3, 2.0, 50, 3)).max_abs, 0.1);
}

}  // namespace

namespace {

// The momentum forms of I: a flow law f(p), and a varying inertia (p = I(t) f).
TEST(ScalarElements, InertiaWithMomentumState) {
  auto lm = load_model_text(R"(
model m {
  Se s (e = 3);
  I body (f = body.p / 2 + body.p^3, p0 = 0.4);
  bond s -> body;
}
)", "m.bgm", {});
  EXPECT_TRUE(var(lm.system, "body.p").start_fixed);
  EXPECT_EQ(var(lm.system, "body.p").start, 0.4);
  Point p;
  const double mom = 0.7;
  p.y = {{"body.e", 3}, {"body.f", mom / 2 + mom * mom * mom}, {"body.p", mom}};
  p.yp = {{"body.p", 3}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
  lm = load_model_text(R"(
model m {
  Se s (e = 3);
  I body (I = 1 + t, p0 = 2);
  bond s -> body;
}
)", "m.bgm", {});
  p.t = 1.5;
  p.y = {{"body.e", 3}, {"body.f", 2.0 / 2.5}, {"body.p", 2.0}};
  p.yp = {{"body.p", 3}};
  EXPECT_LT(evaluate_at(lm.system, p).max_abs, kTol);
}

TEST(ScalarElements, InertiaInitialMomentumOfAConstantInertia) {
  // p0 of a constant inertia becomes the initial flow p0 / I on the bond.
  const auto lm = load_model_text("model m { Se s (e = 0); I body (4, p0 = 2); bond s -> body; }", "m.bgm", {});
  EXPECT_TRUE(var(lm.system, "body.f").start_fixed);
  EXPECT_EQ(var(lm.system, "body.f").start, 0.5);
  // With the bond drawn against the inertia, the bond's flow starts at minus that.
  const auto rev = load_model_text("model m { Se s (e = 0); I body (4, f0 = 2); bond body -> s; }", "m.bgm", {});
  EXPECT_EQ(var(rev.system, "s.f").start, -2.0);
}

TEST(ScalarElements, ComplianceAndConductanceForms) {
  const auto lm = load_model_text(R"(
model m {
  Sf src (f = 0.2);
  0 p;
  C tank (C = 0.5, q0 = 1);
  R valve (f = 3 * sqrt(valve.e));
  bond src -> p -> tank;
  bond p -> valve;
}
)", "m.bgm", {});
  // q = C e => e = 2 q; valve flow 3 sqrt(e); tank inflow = 0.2 - valve flow.
  const double q = 1.3, e = 2 * q, fv = 3 * std::sqrt(e);
  Point pt;
  pt.y = {{"src.e", e}, {"src.f", 0.2}, {"tank.e", e}, {"tank.f", 0.2 - fv}, {"valve.e", e}, {"valve.f", fv},
          {"tank.q", q}};
  pt.yp = {{"tank.q", 0.2 - fv}};
  EXPECT_LT(evaluate_at(lm.system, pt).max_abs, kTol);
}

}  // namespace
