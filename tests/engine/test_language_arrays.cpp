// Arrays of components and loops: a 50-section RC ladder built with `Section s[N]` and
// `for`, equal to the same ladder written section by section and to the matrix
// exponential of its linear system.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "diagnostics/source_error.h"
#include "tests/engine/engine_run.h"
#include "tests/engine/ladder_models.h"

namespace bondsim::test {
namespace {

constexpr int kN = 50;

Recorder run_text(const std::string& text, solve::RunStats* stats = nullptr) {
  return run_model_text(text, "ladder.bgm", 0.5, 0.01, stats);
}

TEST(Arrays, LadderEqualsTheHandWrittenOneAndTheMatrixExponential) {
  solve::RunStats sa, sh;
  const Recorder arrays = run_text(ladder_with_arrays(kN), &sa);
  const Recorder hand = run_text(ladder_by_hand(kN), &sh);
  ASSERT_EQ(arrays.how, solve::RunEnd::Completed);
  ASSERT_EQ(hand.how, solve::RunEnd::Completed);
  ASSERT_EQ(arrays.t.size(), hand.t.size());
  EXPECT_EQ(sa.unknowns, sh.unknowns);
  EXPECT_EQ(sa.steps, sh.steps);  // the same system: the same steps
  // C dv_k/dt = (v_{k-1} - v_k) / R_k - (v_k - v_{k+1}) / R_{k+1}, v_0 = 0, open end.
  const double C = 1e-3;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kN, kN);
  for (int k = 0; k < kN; ++k) {
    const double g = 1.0 / (1.0 + (k + 1) / 100.0);  // the conductance into node k from the left
    A(k, k) -= g / C;
    if (k > 0) {
      A(k, k - 1) += g / C;
      A(k - 1, k - 1) -= g / C;
      A(k - 1, k) += g / C;
    }
  }
  const Eigen::VectorXd v0 = Eigen::VectorXd::Ones(kN);
  double worst = 0.0;
  for (std::size_t i = 0; i < arrays.t.size(); ++i) {
    // The two models give the same equations, maybe in another order: rounding only.
    EXPECT_NEAR(arrays.at(i, "v_first"), hand.at(i, "v_first"), 1e-13) << arrays.t[i];
    EXPECT_NEAR(arrays.at(i, "v_last"), hand.at(i, "v_last"), 1e-13) << arrays.t[i];
    const Eigen::VectorXd v = (A * arrays.t[i]).exp() * v0;
    worst = std::max({worst, std::fabs(arrays.at(i, "v_first") - v[0]), std::fabs(arrays.at(i, "v_last") - v[kN - 1])});
  }
  // IDA at rtol 1e-10 on the ladder's stiff linear system, over 0.5 s: 1.7e-9 V
  // measured; 1e-8.
  EXPECT_LT(worst, 1e-8);
}

TEST(Arrays, Errors) {
  auto error = [](const std::string& body) {
    try {
      graph::load_model_text(ladder_section() + "model m {\n" + body + "}\n", "a.bgm", {});
    } catch (const SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("  Section s[3];\n  Se g (e = 0);\n  bond g -> s[4].a;\n").substr(0, 70),
            "a.bgm:20:15: error: found index 4 into array s, expected 1 to 3");
  EXPECT_EQ(error("  Section s[3];\n  for i in 1:2 { bond x: s[i].b -> s[i+1].a; }\n").substr(0, 56),
            "a.bgm:19:23: error: found named bond x in a loop, expect");
  EXPECT_EQ(error("  parameter i = 1;\n  Section s[3];\n  for i in 1:2 { bond s[i].b -> s[i+1].a; }\n").substr(0, 62),
            "a.bgm:20:7: error: found loop variable 'i', which is already a");
}

}  // namespace
}  // namespace bondsim::test
