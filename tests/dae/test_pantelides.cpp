// Index reduction (dae/pantelides.h through analyse): which equations are
// differentiated, how often, and the first-order form that results.
#include <gtest/gtest.h>

#include <cmath>

#include "bondsim/dae/analysis.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

namespace {
std::size_t count_differential(const IndexOneDae& d) {
  std::size_t n = 0;
  for (const auto& u : d.unknowns) n += u.differential ? 1 : 0;
  return n;
}
}  // namespace

TEST(Pantelides, CartesianPendulumIsIndexThree) {
  // x' = u, y' = v, m u' = -lambda x, m v' = -lambda y - m g, x^2 + y^2 = L^2.
  SystemBuilder b;
  const ExprId x = b.unknown("x", 1.0, true), y = b.unknown("y");
  const ExprId u = b.unknown("u"), v = b.unknown("v"), lam = b.unknown("lambda");
  b.eq(b.der(x), u);
  b.eq(b.der(y), v);
  b.eq(b.der(u), b.neg(b.mul(lam, x)));
  b.eq(b.der(v), b.sub(b.neg(b.mul(lam, y)), b.c(9.81)));
  b.eq(b.add(b.mul(x, x), b.mul(y, y)), b.c(1.0), "rod");
  const IndexOneDae d = analyse(b.take());
  // The constraint twice, x' = u and y' = v once each (Pantelides 1988, the classic case).
  EXPECT_EQ(d.stats.differentiated, 4u);
  EXPECT_EQ(d.stats.max_differentiations, 2u);
  // x, y, u, v, lambda + der(x), der(y) as new unknowns with two chain equations.
  ASSERT_EQ(d.unknowns.size(), 7u);
  EXPECT_EQ(d.equations.size(), 7u);
  EXPECT_EQ(d.stats.chain_equations, 2u);
  EXPECT_EQ(count_differential(d), 6u);
  EXPECT_FALSE(d.unknowns[4].differential);  // lambda stays algebraic
  EXPECT_EQ(d.unknowns[5].name, "der(x)");
  EXPECT_EQ(d.unknowns[5].order, 1u);
  // Constraints: x' = u, y' = v, the rod, and its first derivative.
  ASSERT_EQ(d.constraints.size(), 4u);
  int rod_orders = 0;
  for (const auto& c : d.constraints)
    if (c.origin.rfind("rod", 0) == 0) rod_orders += 1 << c.order;
  EXPECT_EQ(rod_orders, 1 + 2);  // orders 0 and 1
  // On the consistent state x = cos a, y = sin a, x' = -w sin a, y' = w cos a the
  // constraints vanish, and the rod constraint's derivative is 2 x x' + 2 y y'.
  const double a = 0.3, w = 1.7;
  std::vector<double> s(7, 0.0);
  s[0] = std::cos(a);
  s[1] = std::sin(a);
  s[2] = s[5] = -w * std::sin(a);
  s[3] = s[6] = w * std::cos(a);
  for (const auto& c : d.constraints)
    EXPECT_NEAR(evaluate(d.pool, c.residual, 0.0, s.data(), nullptr, nullptr), 0.0, 1e-15)
        << c.origin << ": " << d.text(c.residual);
}

TEST(Pantelides, InertiaDrivenByFlowSource) {
  // Sf -> 1-junction -> I and R: the momentum is dictated by the source.
  SystemBuilder b;
  const ExprId p = b.unknown("I.p", 0.0, true), fI = b.unknown("I.f"), eI = b.unknown("I.e");
  const ExprId fs = b.unknown("Sf.f"), es = b.unknown("Sf.e");
  const ExprId fR = b.unknown("R.f"), eR = b.unknown("R.e");
  b.eq(fs, b.fn(Op::Sin, b.t()), "Sf");
  b.eq(fI, fs, "1-junction flow");
  b.eq(fR, fs, "1-junction flow");
  b.eq(es, b.add(eI, eR), "1-junction effort");
  b.eq(eI, b.der(p), "I (momentum)");
  b.eq(fI, b.div(p, b.c(2.0)), "I (velocity)");
  b.eq(eR, b.mul(b.c(0.5), fR), "R");
  b.output("e_N", es);  // the source's effort needs der(p)
  const IndexOneDae d = analyse(b.take());
  EXPECT_EQ(d.stats.aliases, 3u);              // I.f, R.f, I.e
  EXPECT_EQ(d.stats.explicit_eliminated, 3u);  // Sf.f = sin t, R.e = 0.5 Sf.f, Sf.e = der(p) + R.e
  // Left: sin t = p / 2, and der(p) = w for the output.  The constraint is
  // differentiated once, so p is integrated and w is its derivative.
  EXPECT_EQ(d.stats.differentiated, 1u);
  EXPECT_EQ(d.stats.max_differentiations, 1u);
  ASSERT_EQ(d.constraints.size(), 1u);
  ASSERT_EQ(d.unknowns.size(), 2u);            // p and der(p)
  EXPECT_EQ(d.unknowns[1].name, "der(I.p)");
  EXPECT_EQ(count_differential(d), 1u);
  EXPECT_EQ(d.stats.chain_equations, 0u);
  // The output is e = der(p) + 0.5 f with f = sin t: at t = 0.3 on the solution
  // (p = 2 sin t, der(p) = 2 cos t) it is 2 cos(0.3) + 0.5 sin(0.3).
  const double t = 0.3;
  const double y[2] = {2 * std::sin(t), 2 * std::cos(t)}, yp[2] = {2 * std::cos(t), 0.0};
  EXPECT_NEAR(evaluate(d.pool, d.outputs[0].value, t, y, yp, nullptr),
              2 * std::cos(t) + 0.5 * std::sin(t), 1e-15);
}

TEST(Pantelides, IndexOneSystemIsLeftAlone) {
  SystemBuilder b;
  const ExprId q = b.unknown("q", 1.0, true), f = b.unknown("f");
  b.eq(b.der(q), f);
  b.eq(f, b.neg(b.mul(b.c(3.0), q)));
  const IndexOneDae d = analyse(b.take());
  EXPECT_EQ(d.stats.differentiated, 0u);
  EXPECT_TRUE(d.constraints.empty());
}
