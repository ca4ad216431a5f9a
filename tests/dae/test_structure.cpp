// Structural singularity (dae/structure.h through analyse): the error names the
// equations involved with FILE:LINE:COL and the unknowns.
#include <gtest/gtest.h>

#include "bondsim/dae/analysis.h"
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

TEST(Structure, NonsingularSystemPasses) {
  SystemBuilder b;
  const ExprId x = b.unknown("x"), y = b.unknown("y");
  b.eq(b.der(x), y);
  b.eq(y, b.fn(Op::Sin, x));
  EXPECT_NO_THROW(analyse(b.take()));
}
