// Named bonds (`bond NAME: a -> b;`: NAME.e and NAME.f in the direction of its half-arrow,
// also when the bond is merged through a component port drawn the other way) and vector
// outputs (one column per element), in runs of a source feeding a resistor and a mass.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/source_error.h"
#include "tests/engine/engine_run.h"

namespace bondsim::test {
namespace {

Recorder run_text(const std::string& text) { return run_model_text(text, "b.bgm", 1, 0.5); }

TEST(NamedBonds, EffortAndFlowInTheArrowsDirection) {
  // 4 V drives 2 Ohm and 1 H in series: the common flow is f = 2 (1 - exp(-2 t)).  The
  // resistor sits in a component whose inner arrow points out of its port while `load`
  // points in, so the merged bond runs against one of its segments; `rev` is drawn
  // against the power.  Each name reads its own segment in its own arrow's direction: at
  // the 1-junction every bond carries the common flow, and rev's effort balances the
  // others with the sign of its arrow (rev.e rev.f = -(4 - 2 f) f < 0: power flows
  // into the coil, against rev's arrow).
  const Recorder rec = run_text(R"(
component Outward { port p; R r (R = 2); bond r -> p; }
model m {
  Se src (e = 4);
  Outward w;
  I coil (1, f0 = 0);
  1 j;
  bond supply: src -> j;
  bond load: j -> w.p;
  bond rev: coil -> j;
  output supply_e = supply.e;
  output supply_f = supply.f;
  output P_W = supply.e * supply.f;
  output load_e = load.e;
  output load_f = load.f;
  output rev_e = rev.e;
  output rev_f = rev.f;
}
)");
  ASSERT_EQ(rec.how, solve::RunEnd::Completed);
  ASSERT_EQ(rec.t.size(), 3u);
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double f = 2 * (1 - std::exp(-2 * rec.t[i]));
    // IDA at rtol 1e-10 on one exponential: 1e-10 and below; 1e-8.
    EXPECT_EQ(rec.at(i, "supply_e"), 4.0);
    EXPECT_NEAR(rec.at(i, "supply_f"), f, 1e-8);
    EXPECT_NEAR(rec.at(i, "P_W"), 4 * f, 4e-8);
    EXPECT_NEAR(rec.at(i, "load_e"), 2 * f, 2e-8);
    EXPECT_NEAR(rec.at(i, "load_f"), f, 1e-8);
    EXPECT_NEAR(rec.at(i, "rev_e"), 2 * f - 4, 2e-8);
    EXPECT_NEAR(rec.at(i, "rev_f"), f, 1e-8);
  }
}

TEST(NamedBonds, Errors) {
  auto error = [](const std::string& text) {
    try {
      graph::load_model_text(text, "b.bgm", {});
    } catch (const SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("model m {\n  Se s (e = 1);\n  R r (1);\n  0 j;\n  bond x: s -> j -> r;\n}\n"),
            "b.bgm:5:18: error: found a second arrow in named bond x, expected one bond (a name names one bond)");
  EXPECT_EQ(error("model m {\n  Se s (e = 1);\n  R r (1);\n  bond x: s -> r;\n  output y = x;\n}\n"),
            "b.bgm:5:14: error: found bond 'x' where a value is expected, expected x.e or x.f");
  EXPECT_EQ(error("model m {\n  Se s (e = 1);\n  R r (1);\n  bond x: s -> r;\n  output y = x.q;\n}\n"),
            "b.bgm:5:15: error: found member 'q' of bond x, expected e or f");
}

TEST(VectorOutputs, OneColumnPerElement) {
  const Recorder rec = run_text("model m {\n  output r_m = [1, 2, 3] * t;\n  output M = [1, 2; 3, 4];\n  output s = 5;\n}\n");
  EXPECT_EQ(rec.columns, (std::vector<std::string>{"r_m[1]", "r_m[2]", "r_m[3]", "M[1,1]", "M[1,2]", "M[2,1]",
                                                   "M[2,2]", "s"}));
  ASSERT_EQ(rec.t.size(), 3u);
  EXPECT_EQ(rec.at(2, "r_m[3]"), 3.0);
  EXPECT_EQ(rec.at(2, "M[2,1]"), 3.0);
}

}  // namespace
}  // namespace bondsim::test
