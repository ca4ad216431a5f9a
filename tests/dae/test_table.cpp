// Interpolation tables (dae/table.h) in the expression pool: the tabulated values at the
// nodes exactly, hand-computed values between them, the natural spline's defining
// conditions, and derivatives through Differentiator against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "bondsim/dae/derivative.h"
#include "bondsim/dae/table.h"
#include "bondsim/dae/tape.h"

using namespace bondsim::dae;
using Method = InterpolationTable::Method;

namespace {

InterpolationTable random_table(Method m, unsigned seed, std::size_t n) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> step(0.1, 1.0), val(-2.0, 2.0);
  std::vector<double> x{-0.7}, y{val(gen)};
  for (std::size_t i = 1; i < n; ++i) {
    x.push_back(x.back() + step(gen));
    y.push_back(val(gen));
  }
  return InterpolationTable(x, y, m, "random");
}

TEST(InterpolationTable, ReproducesEveryNodeExactly) {
  for (Method m : {Method::Linear, Method::Cubic})
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const InterpolationTable t = random_table(m, seed, 12);
      for (std::size_t i = 0; i < t.x().size(); ++i) EXPECT_EQ(t.value(t.x()[i], 0), t.y()[i]) << i;
    }
}

TEST(InterpolationTable, LinearBetweenNodesAndBeyond) {
  const InterpolationTable t({0, 1, 3}, {0, 2, -2}, Method::Linear, "l");
  // By hand: slope 2 on [0, 1], -2 on [1, 3]; outside, the end segment continues.
  EXPECT_DOUBLE_EQ(t.value(0.25, 0), 0.5);
  EXPECT_DOUBLE_EQ(t.value(2.0, 0), 0.0);
  EXPECT_DOUBLE_EQ(t.value(2.5, 0), -1.0);
  EXPECT_DOUBLE_EQ(t.value(4.0, 0), -4.0);
  EXPECT_DOUBLE_EQ(t.value(-1.0, 0), -2.0);
  EXPECT_EQ(t.value(0.5, 1), 2.0);
  EXPECT_EQ(t.value(1.0, 1), -2.0);  // a node takes the segment on its right
  EXPECT_EQ(t.value(2.0, 2), 0.0);
}

TEST(InterpolationTable, CubicAgainstItsClosedForm) {
  // Natural spline through (0, 0), (1, 1), (2, 0): S'' = 0 at the ends and, by symmetry,
  // S'(1) = 0, which gives S(x) = 1.5 x - 0.5 x^3 on [0, 1] and S(x) = S(2 - x) on [1, 2].
  const InterpolationTable t({0, 1, 2}, {0, 1, 0}, Method::Cubic, "c");
  for (double x : {0.1, 0.25, 0.5, 0.8, 0.99}) {
    EXPECT_NEAR(t.value(x, 0), 1.5 * x - 0.5 * x * x * x, 1e-15) << x;
    EXPECT_NEAR(t.value(x, 1), 1.5 - 1.5 * x * x, 1e-15) << x;
    EXPECT_NEAR(t.value(x, 2), -3 * x, 1e-15) << x;
    EXPECT_NEAR(t.value(x, 3), -3.0, 1e-15) << x;
    EXPECT_NEAR(t.value(2 - x, 0), 1.5 * x - 0.5 * x * x * x, 1e-15) << x;
    EXPECT_NEAR(t.value(2 - x, 1), -(1.5 - 1.5 * x * x), 1e-15) << x;
  }
  // Beyond the ends: the tangent line, S'(0) = 1.5 and S'(2) = -S'(0) = -1.5.
  EXPECT_NEAR(t.value(-1.0, 0), -1.5, 1e-15);
  EXPECT_NEAR(t.value(3.0, 0), -1.5, 1e-15);
  EXPECT_EQ(t.value(3.0, 2), 0.0);
}

TEST(InterpolationTable, CubicIsTheNaturalSpline) {
  // The conditions that define the natural spline, checked on random data: value, first
  // and second derivative continuous at every inner node, second derivative zero at the
  // ends.  Rounding: the second derivatives of random data on short steps reach O(100);
  // a few ulps of that relative, so 1e-13 relative.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const InterpolationTable t = random_table(Method::Cubic, seed, 15);
    const auto& x = t.x();
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
      const double left = std::nextafter(x[i], -1e9);
      for (unsigned k = 0; k <= 2; ++k)
        EXPECT_NEAR(t.value(left, k), t.value(x[i], k), 1e-13 * (1 + std::fabs(t.value(x[i], k)))) << i << " " << k;
    }
    EXPECT_NEAR(t.value(x.front(), 2), 0.0, 1e-12);
    EXPECT_NEAR(t.value(x.back(), 2), 0.0, 1e-12);
  }
}

TEST(InterpolationTable, LinearDataGivesALine) {
  const InterpolationTable t({0, 0.3, 1, 2.5}, {1, 1.6, 3, 6}, Method::Cubic, "line");
  for (double x : {-1.0, 0.1, 0.7, 2.0, 4.0}) EXPECT_NEAR(t.value(x, 0), 1 + 2 * x, 1e-14) << x;
}

TEST(InterpolationTable, RejectsBadAbscissae) {
  EXPECT_THROW(InterpolationTable({0, 0}, {1, 2}, Method::Linear, "x"), std::invalid_argument);
  EXPECT_THROW(InterpolationTable({0}, {1}, Method::Cubic, "x"), std::invalid_argument);
}

// d/dt of table(x(t)) twice, as index reduction takes it (each derivative of an unknown a
// new unknown: x -> x1 -> x2), against central differences of the spline along
// x(t) = 0.3 + 1.7 t + 0.4 t^2.  The table samples sin at uneven steps, so the spline's
// third derivative is O(1) and, with x' < 4, d3/dt3 S(x(t)) < 100: with h = 1e-4 the
// truncation is h^2 * 100 / 6 ~ 2e-7, the second difference's rounding 1e-16 / h^2 ~ 1e-8,
// so 1e-6 (relative to 1 + the value).  Samples within 2 h of a node, where the third
// derivative jumps, are left out.
TEST(InterpolationTable, DerivativesThroughTheDifferentiator) {
  ExprPool p;
  std::vector<double> xs, ys;
  for (double x = -0.2; x < 6.0; x += 0.25 + 0.2 * std::sin(7 * x) * std::sin(7 * x)) {
    xs.push_back(x);
    ys.push_back(std::sin(x));
  }
  const auto table = std::make_shared<InterpolationTable>(xs, ys, Method::Cubic, "sin");
  const std::uint32_t k = p.add_table(table);
  const ExprId f = p.table(k, 0, p.var(0));
  Differentiator d(p, [&p](ExprId leaf) {
    const Node n = p.node(leaf);
    return n.op == Op::Var ? p.var(n.a + 1) : p.zero();
  });
  const ExprId df = d.derivative(f), ddf = d.derivative(df);
  auto x = [](double t) { return 0.3 + 1.7 * t + 0.4 * t * t; };
  auto S = [&](double t) {
    const double y[1] = {x(t)};
    return evaluate(p, f, t, y, nullptr, nullptr);
  };
  const double h = 1e-4;
  int checked = 0;
  for (double t = 0.05; t < 2.5; t += 0.01) {
    bool near_node = false;
    for (double xn : xs) near_node = near_node || std::fabs(x(t) - xn) < 2 * h * 4;
    if (near_node) continue;
    ++checked;
    const double y[3] = {x(t), 1.7 + 0.8 * t, 0.8};
    const double fd1 = (S(t + h) - S(t - h)) / (2 * h);
    const double fd2 = (S(t + h) - 2 * S(t) + S(t - h)) / (h * h);
    EXPECT_NEAR(evaluate(p, df, t, y, nullptr, nullptr), fd1, 1e-6 * (1 + std::fabs(fd1))) << t;
    EXPECT_NEAR(evaluate(p, ddf, t, y, nullptr, nullptr), fd2, 1e-6 * (1 + std::fabs(fd2))) << t;
  }
  EXPECT_GT(checked, 150);
  // Above the highest non-zero order the pool folds to 0.
  EXPECT_TRUE(p.is_const(p.table(k, 4, p.var(0)), 0.0));
  // A table of a constant is a constant.
  EXPECT_TRUE(p.is_const(p.table(k, 0, p.constant(0.5))));
}

TEST(InterpolationTable, TapeEqualsTheEvaluator) {
  ExprPool p;
  const std::uint32_t lin = p.add_table(std::make_shared<InterpolationTable>(random_table(Method::Linear, 3, 8)));
  const std::uint32_t cub = p.add_table(std::make_shared<InterpolationTable>(random_table(Method::Cubic, 4, 8)));
  const ExprId roots[] = {p.add(p.table(lin, 0, p.var(0)), p.table(cub, 1, p.time())), p.table(cub, 2, p.var(0))};
  const Tape tape(p, roots);
  TapeWorkspace ws(tape);
  for (double t = -1.0; t < 6.0; t += 0.37) {
    const double y[1] = {0.5 * t};
    ws.run(EvalPoint{t, y, nullptr, nullptr, nullptr});
    EXPECT_EQ(ws.root(0), evaluate(p, roots[0], t, y, nullptr, nullptr)) << t;
    EXPECT_EQ(ws.root(1), evaluate(p, roots[1], t, y, nullptr, nullptr)) << t;
  }
}

}  // namespace
