// Alias elimination (dae/alias.h): which unknowns go, what they equal, where their
// start values end up.
#include <gtest/gtest.h>

#include "bondsim/dae/alias.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

namespace {
double value_of(const ExprPool& p, ExprId e, const std::vector<double>& y,
                const std::vector<double>& yp = {}) {
  return evaluate(p, e, 0.0, y.data(), yp.empty() ? nullptr : yp.data(), nullptr);
}
}  // namespace

TEST(Alias, EliminatesEqualOppositeAndConstantUnknowns) {
  // A 1-junction's equal flows and a 0-junction's opposite efforts, a grounded effort.
  SystemBuilder b;
  const ExprId p = b.unknown("p", 2.0, true);  // differentiated: survives
  const ExprId f1 = b.unknown("f1"), f2 = b.unknown("f2"), f3 = b.unknown("f3");
  const ExprId e0 = b.unknown("e0"), e1 = b.unknown("e1");
  b.eq(b.mul(b.c(3.0), f1), p);       // kept: not an alias shape
  b.eq(f2, f1);                       // f2 = f1
  b.eq(b.add(f3, f2), b.c(0.0));      // f3 = -f2 = -f1
  b.eq(e0, b.c(4.5));                 // e0 = 4.5
  b.eq(b.der(p), b.sub(e1, e0));      // kept
  b.eq(e1, b.mul(b.c(-2.0), f3));     // kept (scaled, not an alias)
  const System sys = b.take();
  ExprPool pool = sys.pool;
  const AliasResult r = eliminate_aliases(sys, pool);
  EXPECT_EQ(r.eliminated_count(), 3u);
  EXPECT_FALSE(r.eliminated[0]);
  EXPECT_FALSE(r.eliminated[1]);
  EXPECT_TRUE(r.eliminated[2]);
  EXPECT_TRUE(r.eliminated[3]);
  EXPECT_TRUE(r.eliminated[4]);
  EXPECT_EQ(r.kept, (std::vector<std::size_t>{0, 4, 5}));
  const std::vector<double> y = {2.0, 0.7, 99, 99, 99, 1.25};
  EXPECT_EQ(value_of(pool, r.value[2], y), 0.7);
  EXPECT_EQ(value_of(pool, r.value[3], y), -0.7);
  EXPECT_EQ(value_of(pool, r.value[4], y), 4.5);
  // der(p) = e1 - 4.5 after substitution; e1 = 2 * f1 (f3 = -f1).
  const std::vector<double> yp = {0.5, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(value_of(pool, r.residuals[1], y, yp), 0.5 - (1.25 - 4.5));
  EXPECT_DOUBLE_EQ(value_of(pool, r.residuals[2], y, yp), 1.25 - 2.0 * 0.7);
}

TEST(Alias, DerivativeAliasReplacesAnAlgebraicUnknown) {
  // An I element: e = der(p); the effort is used by a junction.
  SystemBuilder b;
  const ExprId p = b.unknown("p", 0.0, true), e = b.unknown("e"), f = b.unknown("f");
  b.eq(e, b.der(p));
  b.eq(e, b.sub(b.c(1.0), f));
  b.eq(f, b.div(p, b.c(2.0)));  // not an alias: scaled
  const System sys = b.take();
  ExprPool pool = sys.pool;
  const AliasResult r = eliminate_aliases(sys, pool);
  ASSERT_EQ(r.eliminated_count(), 1u);
  EXPECT_TRUE(r.eliminated[1]);
  EXPECT_EQ(r.value[1], pool.der(0));
  EXPECT_EQ(r.kept, (std::vector<std::size_t>{1, 2}));
}

TEST(Alias, KeepsTheDifferentiatedUnknownAndMovesFixedStarts) {
  SystemBuilder b;
  const ExprId a = b.unknown("a", 5.0, true);  // fixed, algebraic
  const ExprId s = b.unknown("s");             // differentiated, no start
  b.eq(a, b.neg(s));                           // a = -s
  b.eq(b.der(s), b.neg(s));
  const System sys = b.take();
  ExprPool pool = sys.pool;
  const AliasResult r = eliminate_aliases(sys, pool);
  EXPECT_TRUE(r.eliminated[0]);
  EXPECT_FALSE(r.eliminated[1]);
  EXPECT_TRUE(r.vars[1].start_fixed);
  EXPECT_EQ(r.vars[1].start, -5.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Alias, ConflictingFixedStartsAreReported) {
  SystemBuilder b;
  const ExprId x = b.unknown("x", 1.0, true), y = b.unknown("y", 2.0, true);
  b.eq(x, y);
  b.eq(b.der(x), b.neg(y));
  const System sys = b.take();
  ExprPool pool = sys.pool;
  const AliasResult r = eliminate_aliases(sys, pool);
  EXPECT_EQ(r.eliminated_count(), 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("is not kept"), std::string::npos) << r.warnings[0];
}

TEST(Alias, RedundantAliasEquationIsLeftForTheStructuralCheck) {
  SystemBuilder b;
  const ExprId x = b.unknown("x"), y = b.unknown("y");
  b.eq(x, y);
  b.eq(y, x);  // the same fact again: after substitution it reads 0 = 0
  b.eq(b.der(x), b.c(1.0));
  const System sys = b.take();
  ExprPool pool = sys.pool;
  const AliasResult r = eliminate_aliases(sys, pool);
  ASSERT_EQ(r.kept.size(), 2u);
  EXPECT_EQ(r.kept[0], 1u);
  EXPECT_TRUE(pool.is_const(r.residuals[0], 0.0));
}
