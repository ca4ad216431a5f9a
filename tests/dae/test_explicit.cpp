// Explicit elimination (dae/explicit.h): which algebraic unknowns are substituted, in
// what order, and what stays (differentiated unknowns, cycles, kept unknowns).
#include <gtest/gtest.h>

#include <cmath>

#include "bondsim/dae/explicit.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

namespace {
struct Case {
  System sys;
  std::vector<ExprId> residuals;
  std::vector<bool> active, differentiated, keep;
};
Case prepare(System sys, std::vector<bool> differentiated = {}) {
  Case in;
  for (const auto& e : sys.eqs) in.residuals.push_back(e.residual);
  in.active.assign(sys.vars.size(), true);
  in.differentiated = differentiated.empty() ? std::vector<bool>(sys.vars.size(), false) : differentiated;
  in.keep.assign(sys.vars.size(), false);
  in.sys = std::move(sys);
  return in;
}
}  // namespace

TEST(Explicit, ConstitutiveLawsGoBeforeTheBalanceThatUsesThem) {
  // A 1-junction: e_s - e_I - e_C - e_R = 0 with e_C = k q, e_R = c f, e_s = sin t, and
  // e_I = m der(f).  The laws define their efforts; the balance defines e_I; the I law
  // (with a derivative, visited last) is what remains: m der(f) = sin t - k q - c f.
  SystemBuilder b;
  const ExprId f = b.unknown("f"), q = b.unknown("q");
  const ExprId eI = b.unknown("eI"), eC = b.unknown("eC"), eR = b.unknown("eR"), es = b.unknown("es");
  b.eq(b.sub(b.sub(b.sub(es, eI), eC), eR), b.c(0.0), "balance");
  b.eq(eI, b.mul(b.c(2.0), b.der(f)), "I");
  b.eq(eC, b.mul(b.c(50.0), q), "C");
  b.eq(eR, b.mul(b.c(3.0), f), "R");
  b.eq(es, b.fn(Op::Sin, b.t()), "Se");
  b.eq(b.der(q), f, "C rate");
  Case in = prepare(b.take(), {true, true, false, false, false, false});
  const ExplicitResult r = eliminate_explicit(in.sys.pool, in.residuals, in.active, in.differentiated, in.keep);
  EXPECT_EQ(r.count, 4u);
  EXPECT_EQ(r.eliminated, (std::vector<bool>{false, false, true, true, true, true}));
  EXPECT_EQ(r.removed, (std::vector<bool>{true, false, true, true, true, false}));
  // The I law after substitution, at a point: (sin t - 50 q - 3 f) - 2 der(f).
  const double y[6] = {0.3, 0.1, 0, 0, 0, 0}, yp[6] = {0.7, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(evaluate(in.sys.pool, r.residuals[1], 0.5, y, yp, nullptr),
                   (std::sin(0.5) - 50 * 0.1 - 3 * 0.3) - 2 * 0.7);
  // The values of the eliminated efforts are exact functions of the states.
  EXPECT_DOUBLE_EQ(evaluate(in.sys.pool, r.value[3], 0.5, y, yp, nullptr), 5.0);
}

TEST(Explicit, DifferentiatedAndKeptUnknownsStay) {
  SystemBuilder b;
  const ExprId x = b.unknown("x"), y = b.unknown("y"), z = b.unknown("z");
  b.eq(x, b.fn(Op::Cos, b.t()));   // x is differentiated elsewhere: stays
  b.eq(b.der(x), y);               // y = der(x) would define y, but y is kept
  b.eq(z, b.mul(y, y));            // z = y^2: eliminated
  Case in = prepare(b.take(), {true, false, false});
  in.keep[1] = true;
  const ExplicitResult r = eliminate_explicit(in.sys.pool, in.residuals, in.active, in.differentiated, in.keep);
  EXPECT_EQ(r.eliminated, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(r.count, 1u);
}

TEST(Explicit, NoCycleThroughEarlierDefinitions) {
  // a = b + 1 and b = 2 a + c: substituting both would leave b = 2 (b + 1) + c, a
  // definition of b through itself.  One is substituted, the other stays an equation.
  SystemBuilder b;
  const ExprId a = b.unknown("a"), bb = b.unknown("b"), c = b.unknown("c");
  b.eq(a, b.add(bb, b.c(1.0)));
  b.eq(bb, b.add(b.mul(b.c(2.0), a), c));
  b.eq(c, b.fn(Op::Sin, b.t()));
  Case in = prepare(b.take());
  const ExplicitResult r = eliminate_explicit(in.sys.pool, in.residuals, in.active, in.differentiated, in.keep);
  EXPECT_EQ(r.count, 2u);  // c, and one of a, b
  EXPECT_TRUE(r.eliminated[2]);
  EXPECT_NE(r.eliminated[0], r.eliminated[1]);
  // What remains has one unknown left (a or b); the solution is b = 2 (b + 1) + sin t,
  // i.e. b = -2 - sin t and a = -1 - sin t, which must zero the remaining equation.
  const std::size_t left = r.removed[0] ? 1 : 0;
  const double t = 0.4;
  std::vector<double> y = {-1 - std::sin(t), -2 - std::sin(t), 0};
  EXPECT_NEAR(evaluate(in.sys.pool, r.residuals[left], t, y.data(), nullptr, nullptr), 0.0, 1e-15);
}

TEST(Explicit, ScaledTermsAreSolvedExactly) {
  SystemBuilder b;
  const ExprId x = b.unknown("x"), s = b.unknown("s");
  b.eq(b.mul(b.c(4.0), x), b.add(s, b.c(2.0)));  // 4 x = s + 2
  b.eq(b.der(s), b.neg(x));
  Case in = prepare(b.take(), {false, true});
  const ExplicitResult r = eliminate_explicit(in.sys.pool, in.residuals, in.active, in.differentiated, in.keep);
  ASSERT_TRUE(r.eliminated[0]);
  const double y[2] = {0, 6.0};
  EXPECT_EQ(evaluate(in.sys.pool, r.value[0], 0, y, nullptr, nullptr), 2.0);
}
