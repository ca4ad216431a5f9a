// The structural check (dae/structure.h, directly and through analyse): a singular
// system's error names the equations involved with FILE:LINE:COL and the unknowns; a
// nonsingular one gives its matching and the DAE derived by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "bondsim/dae/structure.h"
#include "diagnostics/source_error.h"
#include "tests/dae/system_builder.h"

using namespace bondsim::dae;
using bondsim::test::SystemBuilder;

namespace {
std::string error_of(System sys) {
  try {
    analyse(sys);
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Structure, OverDeterminedEquationsAreNamedWithTheirLocation) {
  SystemBuilder b;
  const ExprId x = b.unknown("mass.p"), y = b.unknown("spring.q"), z = b.unknown("free.z");
  b.eq(b.der(x), b.mul(b.c(2.0), y), "mass (I: momentum)");       // line 10
  b.eq(b.mul(x, y), b.c(1.0), "spring (C: constitutive)");         // line 11
  b.eq(b.add(x, b.mul(y, y)), b.t(), "damper (R: constitutive)"); // line 12
  // z appears nowhere: three equations fight over {x, y}.
  (void)z;
  const std::string msg = error_of(b.take());
  ASSERT_FALSE(msg.empty());
  EXPECT_EQ(msg.rfind("test.bgm:10:5: error: structurally singular system", 0), 0u) << msg;
  EXPECT_NE(msg.find("3 equations constrain only 2 unknowns (mass.p, spring.q)"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("test.bgm:11:5: equation of spring (C: constitutive)"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("test.bgm:12:5: equation of damper"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not determined by any equation: free.z"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected one equation for each unknown"), std::string::npos) << msg;
}

TEST(Structure, UnderDeterminedUnknownsAreNamed) {
  SystemBuilder b;
  const ExprId x = b.unknown("a.x"), y = b.unknown("a.y"), w = b.unknown("b.w");
  b.eq(b.der(x), b.c(1.0), "a (integrator)");     // line 10
  b.eq(b.add(y, w), b.t(), "b (sum)");            // line 11: y and w, one equation
  const std::string msg = error_of(b.take());
  EXPECT_EQ(msg.rfind("test.bgm:11:5: error: structurally singular system", 0), 0u) << msg;
  EXPECT_NE(msg.find("(2 equations, 3 unknowns)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("under-determined part: 1 equation for 2 unknowns (a.y, b.w)"),
            std::string::npos)
      << msg;
}

TEST(Structure, EquationLeftEmptyByAliasesIsReportedAsRedundant) {
  SystemBuilder b;
  const ExprId x = b.unknown("j.f1"), y = b.unknown("j.f2");
  b.eq(x, y, "junction 1");
  b.eq(y, x, "junction 1 again");  // line 11
  const std::string msg = error_of(b.take());
  EXPECT_NE(msg.find("test.bgm:11:5: equation of junction 1 again"), std::string::npos) << msg;
  EXPECT_NE(msg.find("redundant or contradictory"), std::string::npos) << msg;
}

TEST(Structure, TheMatchingOfANonsingularSystemIsItsOnlyOne) {
  // Incidence (rows = equations, columns = unknowns) with exactly one perfect matching,
  // found by hand: row 0 holds only column 2; then row 1 must take column 0, row 2
  // column 3, and row 3 the column 1 left.
  Bipartite g;
  g.rows = g.cols = 4;
  g.row_cols = {{2}, {2, 0}, {0, 3}, {3, 1, 0}};
  const std::vector<EquationInfo> eqs(4);
  const std::vector<UnknownInfo> unknowns = {{"u0", {}}, {"u1", {}}, {"u2", {}}, {"u3", {}}};
  const Matching m = check_structure(g, eqs, unknowns);
  EXPECT_TRUE(m.perfect());
  EXPECT_EQ(m.size, 4u);
  EXPECT_EQ(m.row_to_col, (std::vector<std::int64_t>{2, 0, 3, 1}));
  EXPECT_EQ(m.col_to_row, (std::vector<std::int64_t>{1, 3, 0, 2}));
}

TEST(Structure, NonsingularSystemAnalysesToItsOneState) {
  // der(x) = y, y = sin(x): the first equation makes y an alias of der(x) (stage 1
  // removes it with its equation), the second becomes der(x) = sin(x): one differential
  // unknown x, one equation 0 = der(x) - sin(x) from line 11, nothing differentiated.
  SystemBuilder b;
  const ExprId x = b.unknown("x"), y = b.unknown("y");
  b.eq(b.der(x), y);
  b.eq(y, b.fn(Op::Sin, x));
  const IndexOneDae d = analyse(b.take());
  EXPECT_EQ(d.stats.model_unknowns, 2u);
  EXPECT_EQ(d.stats.model_equations, 2u);
  EXPECT_EQ(d.stats.aliases, 1u);
  EXPECT_EQ(d.aliases, (std::vector<std::string>{"y = der(x)"}));
  EXPECT_EQ(d.stats.explicit_eliminated, 0u);
  EXPECT_EQ(d.stats.differentiated, 0u);
  EXPECT_EQ(d.stats.chain_equations, 0u);
  ASSERT_EQ(d.unknowns.size(), 1u);
  EXPECT_EQ(d.unknowns[0].name, "x");
  EXPECT_TRUE(d.unknowns[0].differential);
  EXPECT_EQ(d.unknowns[0].order, 0u);
  ASSERT_EQ(d.equations.size(), 1u);
  EXPECT_TRUE(d.constraints.empty());
  EXPECT_EQ(d.equations[0].where.line, 11);
  EXPECT_EQ(d.equations[0].order, 0u);
  EXPECT_EQ(d.text(d.equations[0].residual), "(der(x) - sin(x))");
  // The residual against its closed form at a few (x, x') pairs.
  for (const auto& [X, XP] : {std::pair{0.3, 0.5}, std::pair{-1.2, 2.0}, std::pair{2.5, -0.7}}) {
    const double yv[1] = {X}, ypv[1] = {XP};
    const double r = evaluate(d.pool, d.equations[0].residual, 0.0, yv, ypv, nullptr);
    EXPECT_DOUBLE_EQ(r, XP - std::sin(X)) << "x = " << X << ", x' = " << XP;
  }
}
