// Vector bonds, matrix-valued element parameters, modulated transformers/gyrators,
// integrators and implicit equations on states.  Residuals are evaluated at points
// built from the hand-derived physics; tolerance 1e-12 (a few flops on O(10) values,
// except where noted).
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::testing::evaluate_at;
using bondsim::testing::Point;
using bondsim::testing::var;

constexpr double kTol = 1e-12;

void put(Point& p, const std::string& name, std::initializer_list<double> v, bool rate = false) {
  int i = 1;
  for (double x : v) (rate ? p.yp : p.y)[name + "[" + std::to_string(i++) + "]"] = x;
}

TEST(Vectors, ThreeDimensionalMassSpringDamper) {
  const auto lm = load_model_text(R"(
model v3 {
  parameter m = 2;
  parameter K = diag(10, 20, 30);
  Se g (e = m * [0, 0, -9.81]);
  1 v;                     // its dimension follows from its bonds
  I body (m, f0 = [1, 0, 0]);
  C spring (k = K, q0 = 0.1);
  R damp (0.5);            // a scalar acts on each component
  bond g -> v;
  bond v -> body;
  bond v -> spring;
  bond v -> damp;
  output z_m = spring.q[3];
}
)", "v3.bgm", {});
  const auto& s = lm.system;
  EXPECT_EQ(s.vars.size(), 27u);  // 4 bonds x (e, f) x 3 + q x 3
  EXPECT_EQ(s.eqs.size(), 27u);
  for (const auto& b : lm.graph.bonds) EXPECT_EQ(b.dim, 3);
  EXPECT_TRUE(var(s, "body.f[1]").start_fixed);
  EXPECT_EQ(var(s, "body.f[1]").start, 1.0);
  EXPECT_EQ(var(s, "spring.q[3]").start, 0.1);  // a scalar initial value fills the vector
  const double x[3] = {0.1, -0.2, 0.05}, v[3] = {0.3, 0.0, -1.0}, G[3] = {0, 0, -19.62};
  const double k[3] = {10, 20, 30};
  Point p;
  for (int i = 0; i < 3; ++i) {
    const std::string ix = "[" + std::to_string(i + 1) + "]";
    const double a = (G[i] - k[i] * x[i] - 0.5 * v[i]) / 2;
    p.y["g.e" + ix] = G[i];
    p.y["g.f" + ix] = v[i];
    p.y["body.e" + ix] = 2 * a;
    p.y["body.f" + ix] = v[i];
    p.y["spring.e" + ix] = k[i] * x[i];
    p.y["spring.f" + ix] = v[i];
    p.y["damp.e" + ix] = 0.5 * v[i];
    p.y["damp.f" + ix] = v[i];
    p.y["spring.q" + ix] = x[i];
    p.yp["body.f" + ix] = a;
    p.yp["spring.q" + ix] = v[i];
  }
  const auto r = evaluate_at(s, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  // A non-diagonal coupling would be caught: swap two spring forces.
  std::swap(p.y["spring.e[1]"], p.y["spring.e[2]"]);
  EXPECT_GT(evaluate_at(s, p).max_abs, 0.1);
}

TEST(Vectors, LeverAsModulatedTransformerFromAScalarToAPlanarVelocity) {
  // Angle from the integral of the shaft speed; the tip velocity of a rod of length L
  // is L*[-sin(th), cos(th)] * omega; the torque is the transposed map of the tip force.
  const auto lm = load_model_text(R"(
model crank {
  parameter L = 0.5;
  Sf drive (f = 2);
  1 w;
  signal theta = integral(w.f, 0.3);
  MTF arm (m = [-L * sin(theta), L * cos(theta)]);
  1 tip;
  I mass (3);
  bond drive -> w -> arm -> tip -> mass;
  output theta_rad = theta;
}
)", "crank.bgm", {});
  const auto& s = lm.system;
  EXPECT_TRUE(var(s, "theta").start_fixed);
  EXPECT_EQ(var(s, "theta").start, 0.3);
  const double th = 0.7, om = 2, L = 0.5;
  const double vx = -L * std::sin(th) * om, vy = L * std::cos(th) * om;
  const double Fx = 1.5, Fy = -2.5;  // mass efforts; the rates follow from F = m a
  const double tau = -L * std::sin(th) * Fx + L * std::cos(th) * Fy;
  Point p;
  p.y = {{"drive.e", tau}, {"drive.f", om}, {"theta", th}, {"arm.p1.e", tau}, {"arm.p1.f", om}};
  put(p, "arm.p2.e", {Fx, Fy});
  put(p, "arm.p2.f", {vx, vy});
  put(p, "mass.e", {Fx, Fy});
  put(p, "mass.f", {vx, vy});
  put(p, "mass.f", {Fx / 3, Fy / 3}, true);
  p.yp["theta"] = om;
  const auto r = evaluate_at(s, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
  for (const auto& b : lm.graph.bonds)
    EXPECT_EQ(b.dim, b.name == "drive" || b.name == "arm.p1" ? 1 : 2) << b.name;
}

TEST(Vectors, GyratorsScalarAndMatrix) {
  // DC motor: i -> torque k i, back emf k w.
  const auto lm = load_model_text(R"(
model motor {
  Se u (e = 12);
  1 current;
  R coil (2);
  GY k (r = 0.1);
  1 speed;
  R load (0.01);
  bond u -> current -> coil;
  bond current -> k -> speed -> load;
}
)", "motor.bgm", {});
  // Steady state: 12 = 2 i + 0.1 w, 0.1 i = 0.01 w  =>  w = 10 i, i = 12 / 3 = 4, w = 40.
  Point p;
  p.y = {{"u.e", 12},    {"u.f", 4},    {"coil.e", 8},   {"coil.f", 4},  {"k.p1.e", 4},
         {"k.p1.f", 4},  {"k.p2.e", 0.4}, {"k.p2.f", 40}, {"load.e", 0.4}, {"load.f", 40}};
  const auto r = evaluate_at(lm.system, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
}

TEST(Vectors, MatrixGyratorAndSkew) {
  const auto lm = load_model_text(R"(
model g {
  signal w = [1, 2, 3];
  Sf a (f = [0.5, -1, 2]);
  MGY gy (r = 2 * skew(w));
  Sf b (f = [4, 5, 6]);
  bond a -> gy;
  bond gy -> b;  // power out of gy's p2 into b (b's port sees it against its reference)
}
)", "g.bgm", {});
  // skew(w) x = w x x.  p2.e = 2 skew(w) f1; p1.e = (2 skew(w))' p2.f = -2 skew(w) p2.f.
  const double w[3] = {1, 2, 3}, f1[3] = {0.5, -1, 2}, fb[3] = {4, 5, 6};
  auto cross = [](const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
  };
  double e2[3], e1[3], f2[3];
  cross(w, f1, e2);
  // The bond gy -> b points into b; b delivers fb out of itself, so the bond flow is -fb,
  // and gy's p2 (reference out, arrow out) sees the bond flow: f2 = -fb.
  for (int i = 0; i < 3; ++i) f2[i] = -fb[i];
  cross(w, f2, e1);
  Point p;
  put(p, "gy.p1.e", {-2 * e1[0], -2 * e1[1], -2 * e1[2]});  // named after the end power enters
  put(p, "gy.p1.f", {f1[0], f1[1], f1[2]});
  put(p, "b.e", {2 * e2[0], 2 * e2[1], 2 * e2[2]});
  put(p, "b.f", {f2[0], f2[1], f2[2]});
  const auto r = evaluate_at(lm.system, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
}

TEST(Vectors, RotationMatrixStateWithImplicitEquation) {
  const auto lm = load_model_text(R"(
model spin {
  parameter w = [0, 0, 1.5];
  state R [3, 3] = eye(3);
  equation der(R) = R * skew(w);
  output r11 = R[1, 1];
}
)", "spin.bgm", {});
  const auto& s = lm.system;
  ASSERT_EQ(s.vars.size(), 9u);
  ASSERT_EQ(s.eqs.size(), 9u);
  EXPECT_TRUE(var(s, "R[2,2]").start_fixed);
  EXPECT_EQ(var(s, "R[2,2]").start, 1.0);
  EXPECT_EQ(var(s, "R[1,2]").start, 0.0);
  // The exact solution R(t) = Rz(1.5 t) satisfies R' = R skew(w).
  const double t = 0.8, a = 1.5 * t, c = std::cos(a), sn = std::sin(a);
  const double Rm[3][3] = {{c, -sn, 0}, {sn, c, 0}, {0, 0, 1}};
  const double dR[3][3] = {{-1.5 * sn, -1.5 * c, 0}, {1.5 * c, -1.5 * sn, 0}, {0, 0, 0}};
  Point p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::string n = "R[" + std::to_string(i + 1) + "," + std::to_string(j + 1) + "]";
      p.y[n] = Rm[i][j];
      p.yp[n] = dR[i][j];
    }
  const auto r = evaluate_at(s, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
}

TEST(Vectors, ImplicitEquationOnVectorPortsOfAComponent) {
  // Euler's gyroscopic term as a component with its own equation:
  // torque = J dw/dt + w x (J w).
  const auto lm = load_model_text(R"(
component Rotor {
  parameter J = diag(1, 2, 3);
  port w [3];
  equation w.e = J * der(w.f) + cross(w.f, J * w.f);
}
model m {
  Se torque (e = [0.1, 0.2, 0.3]);
  Rotor r;
  bond torque -> r.w;
}
)", "m.bgm", {});
  const double w[3] = {0.4, -0.5, 0.6}, J[3] = {1, 2, 3}, T[3] = {0.1, 0.2, 0.3};
  const double h[3] = {J[0] * w[0], J[1] * w[1], J[2] * w[2]};
  const double g[3] = {w[1] * h[2] - w[2] * h[1], w[2] * h[0] - w[0] * h[2], w[0] * h[1] - w[1] * h[0]};
  Point p;
  put(p, "r.w.e", {T[0], T[1], T[2]});
  put(p, "r.w.f", {w[0], w[1], w[2]});
  put(p, "r.w.f", {(T[0] - g[0]) / J[0], (T[1] - g[1]) / J[1], (T[2] - g[2]) / J[2]}, true);
  const auto r = evaluate_at(lm.system, p);
  EXPECT_LT(r.max_abs, kTol) << r.worst;
}

TEST(Vectors, NonlinearElementsAndContactSelect) {
  const auto lm = load_model_text(R"(
model bounce {
  parameter k = 1e4;
  parameter g = 9.81;
  Se weight (e = -g);
  1 v;
  I mass (1, f0 = 0);
  C ground (e = if(ground.q < 0, -k * ground.q, 0), q0 = 0.5);
  R friction (e = 0.3 * tanh(friction.f / 0.01));
  bond weight -> v -> mass;
  bond v -> ground;
  bond v -> friction;
}
)", "b.bgm", {});
  auto at = [&](double q, double vel) {
    const double fc = q < 0 ? -1e4 * q : 0.0;
    const double fr = 0.3 * std::tanh(vel / 0.01);
    Point p;
    p.y = {{"weight.e", -9.81}, {"weight.f", vel}, {"mass.e", -9.81 - fc - fr}, {"mass.f", vel},
           {"ground.e", fc},    {"ground.f", vel},  {"friction.e", fr},          {"friction.f", vel},
           {"ground.q", q}};
    p.yp = {{"mass.f", -9.81 - fc - fr}, {"ground.q", vel}};
    return p;
  };
  // Tolerance 1e-9: the contact force is 1e4 * q, so residual rounding is ~1e-12 * 1e2.
  EXPECT_LT(evaluate_at(lm.system, at(0.2, -1)).max_abs, 1e-9);
  EXPECT_LT(evaluate_at(lm.system, at(-0.01, -1)).max_abs, 1e-9);
  EXPECT_LT(evaluate_at(lm.system, at(-0.01, 0.004)).max_abs, 1e-9);
  bool has_select = false;
  for (const auto& eq : lm.system.eqs) {
    std::vector<bondsim::dae::ExprId> stack{eq.residual};
    while (!stack.empty()) {
      const auto n = lm.system.pool.node(stack.back());
      stack.pop_back();
      if (n.op == bondsim::dae::Op::Select) has_select = true;
      const int k = bondsim::dae::arity(n.op);
      if (k > 0) stack.push_back(n.a);
      if (k > 1) stack.push_back(n.b);
      if (k > 2) stack.push_back(n.c);
    }
  }
  EXPECT_TRUE(has_select);
}

}  // namespace
