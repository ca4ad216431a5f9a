// A model's own `input NAME (= START)?;`: an external input (System::inputs, external),
// a piecewise-constant leaf the equations read, set by whoever runs the model.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::testing::evaluate_at;
using bondsim::testing::Point;

TEST(ModelInputs, AreExternalInputsWithTheirStartValues) {
  const auto lm = load_model_text(R"(
component Motor {
  input current;
  port shaft out;
  Se torque (e = 0.5 * current);
  bond torque -> shaft;
}
model drive {
  parameter i0 = 1.5;
  input F_N = 2 * i0;
  input i_A;
  Motor mot (current = i_A);
  R friction (0.1);
  bond mot.shaft -> friction;
  Se push (e = F_N);
  R damper (4);
  bond push -> damper;
  output w_radps = friction.f;
}
)", "drive.bgm", {});
  const auto& s = lm.system;
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].name, "F_N");
  EXPECT_EQ(s.inputs[0].initial, 3.0);
  EXPECT_TRUE(s.inputs[0].external);
  EXPECT_EQ(s.inputs[1].name, "i_A");
  EXPECT_EQ(s.inputs[1].initial, 0.0);
  EXPECT_TRUE(s.inputs[1].external);
  EXPECT_EQ(s.inputs[0].where.line, 10);
  // The equations read the inputs' current values: friction.e = 0.5 i_A, damper.e = F_N.
  Point p;
  p.inputs = {8.0, 2.0};
  p.y = {{"friction.e", 1.0}, {"friction.f", 10.0}, {"damper.e", 8.0}, {"damper.f", 2.0}};
  EXPECT_LT(evaluate_at(s, p).max_abs, 1e-12);
}

TEST(ModelInputs, ComponentInputsStayBoundSignals) {
  const auto lm = load_model_text(R"(
component Src { input u = 3; port p out; Se s (e = u); bond s -> p; }
model m { Src a; Src b (u = 2 * t); R r1 (1); R r2 (1); bond a.p -> r1; bond b.p -> r2; }
)", "m.bgm", {});
  EXPECT_TRUE(lm.system.inputs.empty());
}

TEST(ModelInputs, ErrorsNameTheDeclaration) {
  auto message = [](const std::string& text) {
    try {
      load_model_text(text, "m.bgm", {});
    } catch (const bondsim::SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("model m {\n  input u = sin(t);\n  Se s (e = u); R r (1); bond s -> r;\n}\n")
                .find("m.bgm:2:17: error: found the time t in the start value of input u"),
            std::string::npos);
  EXPECT_NE(message("model m {\n  input u[2];\n  Se s (e = u[1]); R r (1); bond s -> r;\n}\n")
                .find("m.bgm:2:9: error: found a shape for input u of model m, expected a scalar input"),
            std::string::npos);
  // An initial value must be constant; an input is not.
  EXPECT_NE(message("model m {\n  input u;\n  Se s (e = 1); 1 j; I mass (1, f0 = u); bond s -> j -> mass;\n}\n")
                .find("m.bgm:3:38: error: found input u of the model"),
            std::string::npos)
      << message("model m {\n  input u;\n  Se s (e = 1); 1 j; I mass (1, f0 = u); bond s -> j -> mass;\n}\n");
}

}  // namespace
