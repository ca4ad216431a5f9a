// The ipc component (the paper's ring): sent signals in order, received signals as
// System::inputs (piecewise-constant leaves usable in equations, and result columns),
// the exchange interval and the server.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/graph/load_model.h"
#include "tests/graph/system_eval.h"

namespace {

using bondsim::graph::load_model_text;
using bondsim::testing::evaluate_at;
using bondsim::testing::output_at;
using bondsim::testing::Point;

TEST(Ipc, SendsReceivesIntervalServer) {
  const auto lm = load_model_text(R"(
model robot {
  state q1 = 0.5;
  equation der(q1) = -0.1;
  variable tip_error;
  ipc ring (server = "visual-host:5005", interval = 0.05) {
    send q1_rad = q1;
    send q2_rad = 2 * q1;
    receive Point1_x_mm;
    receive Point1_y_mm = 3;
  }
  equation tip_error = Point1_x_mm - 1000 * q1;
  output q1_rad = q1;
}
)", "robot.bgm", {});
  const auto& s = lm.system;
  ASSERT_TRUE(s.ipc.has_value());
  EXPECT_EQ(s.ipc->server, "visual-host:5005");
  EXPECT_EQ(s.ipc->interval, 0.05);
  ASSERT_EQ(s.ipc->sends.size(), 2u);
  EXPECT_EQ(s.ipc->sends[0].name, "q1_rad");
  EXPECT_EQ(s.ipc->sends[1].name, "q2_rad");
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].name, "Point1_x_mm");
  EXPECT_EQ(s.inputs[0].initial, 0.0);
  EXPECT_EQ(s.inputs[1].name, "Point1_y_mm");
  EXPECT_EQ(s.inputs[1].initial, 3.0);
  EXPECT_EQ(s.ipc->receives, (std::vector<std::uint32_t>{0, 1}));
  // Received signals are result columns too, in statement order.
  ASSERT_EQ(s.outputs.size(), 3u);
  EXPECT_EQ(s.outputs[0].column, "Point1_x_mm");
  EXPECT_EQ(s.outputs[1].column, "Point1_y_mm");
  EXPECT_EQ(s.outputs[2].column, "q1_rad");
  Point p;
  p.y = {{"q1", 0.4}, {"tip_error", 7}};
  p.yp = {{"q1", -0.1}};
  p.inputs = {407, 3};
  EXPECT_LT(evaluate_at(s, p).max_abs, 1e-12);
  EXPECT_EQ(output_at(s, "Point1_x_mm", p), 407);
  const double y[2] = {0.4, 7};
  EXPECT_DOUBLE_EQ(bondsim::dae::evaluate(s.pool, s.ipc->sends[1].value, 0, y, nullptr, p.inputs.data()), 0.8);
}

TEST(Ipc, DefaultsAndNoIpc) {
  auto lm = load_model_text("model m { ipc { send a = t; } }", "m.bgm", {});
  ASSERT_TRUE(lm.system.ipc.has_value());
  EXPECT_EQ(lm.system.ipc->server, "");
  EXPECT_EQ(lm.system.ipc->interval, 0.0);
  lm = load_model_text("model m { state x = 1; equation der(x) = -x; }", "m.bgm", {});
  EXPECT_FALSE(lm.system.ipc.has_value());
}

TEST(Ipc, InsideAComponentReceivesAreVisibleThere) {
  const auto lm = load_model_text(R"(
component Ring {
  input angle;
  ipc (interval = 0.01) { send q_rad = angle; receive Point1_z_mm; }
  signal z_m = Point1_z_mm / 1000;
}
model m {
  state a = 0;
  equation der(a) = 1;
  Ring ring (angle = a);
  output z_m = ring.z_m;
}
)", "m.bgm", {});
  ASSERT_TRUE(lm.system.ipc.has_value());
  EXPECT_EQ(lm.system.inputs[0].name, "Point1_z_mm");
  Point p;
  p.y = {{"a", 0}};
  p.inputs = {250};
  EXPECT_DOUBLE_EQ(output_at(lm.system, "z_m", p), 0.25);
}

TEST(Ipc, ReceivedNameMustNotBeAColumnAlready) {
  try {
    load_model_text("model m {\n  output r = 1 * t;\n  ipc { receive r; }\n}", "m.bgm", {});
    FAIL();
  } catch (const bondsim::SourceError& e) {
    // The received name is declared in the model's namespace; the output is a column.
    EXPECT_EQ(e.where().line, 3) << e.what();
  }
}

TEST(Ipc, ReceiveContactDeclaresThePairsSignalsAndColumns) {
  const auto lm = load_model_text(R"(
model m {
  state x = 0;
  equation der(x) = 1;
  ipc ring {
    send x1_mm = 1000 * x;
    receive Point1_x_mm;
    receive contact Tip;
  }
  output gap_mm = Tip_d_mm - 1;
}
)", "m.bgm", {});
  const auto& s = lm.system;
  ASSERT_TRUE(s.ipc.has_value());
  EXPECT_EQ(s.ipc->contacts, std::vector<std::string>{"Tip"});
  // Point 1's ten fields and the point count, then points 2, 3 and 4 (a manifold's most).
  std::vector<std::string> names{"Point1_x_mm", "Tip_d_mm", "Tip_ax_mm", "Tip_ay_mm", "Tip_az_mm", "Tip_bx_mm",
                                 "Tip_by_mm", "Tip_bz_mm", "Tip_nx", "Tip_ny", "Tip_nz", "Tip_points"};
  for (const char* k : {"2", "3", "4"})
    for (const char* f : {"d_mm", "ax_mm", "ay_mm", "az_mm", "bx_mm", "by_mm", "bz_mm", "nx", "ny", "nz"})
      names.push_back(std::string("Tip_") + k + "_" + f);
  ASSERT_EQ(names.size(), 42u);
  ASSERT_EQ(s.inputs.size(), names.size());
  ASSERT_EQ(s.ipc->receives.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(s.inputs[s.ipc->receives[i]].name, names[i]);
    EXPECT_EQ(s.inputs[i].initial, 0.0);
    EXPECT_EQ(s.inputs[i].where.line, i == 0 ? 7 : 8);
    // Each received signal is a result column of its name, in statement order.
    EXPECT_EQ(s.outputs[i].column, names[i]);
  }
  EXPECT_EQ(s.inputs[1].where.column, 21) << "located at the pair's name";
  // The signals are inputs usable in expressions, like any received signal.
  Point p;
  p.y = {{"x", 0}};
  p.inputs.assign(names.size(), 0.0);
  p.inputs[1] = 12.5;
  EXPECT_DOUBLE_EQ(output_at(s, "gap_mm", p), 11.5);
}

TEST(Ipc, ReceiveContactErrors) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      load_model_text(text, "m.bgm", {});
    } catch (const bondsim::SourceError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("model m {\n  ipc { receive contact Tip; receive contact Tip; }\n}")
                .find("m.bgm:2:46: error: found a second receive contact 'Tip', expected unique pair names"),
            std::string::npos);
  EXPECT_NE(error_of("model m {\n  ipc { receive Tip_nx; receive contact Tip; }\n}")
                .find("m.bgm:2:41: error: found a second receive 'Tip_nx', expected unique names"),
            std::string::npos);
  EXPECT_NE(error_of("model m {\n  ipc { receive contact Tip = 1; }\n}").find("m.bgm:2:29: error: found '='"),
            std::string::npos)
      << error_of("model m {\n  ipc { receive contact Tip = 1; }\n}");
  // `contact` alone is still a plain received name.
  EXPECT_EQ(error_of("model m {\n  ipc { receive contact; }\n}"), "no error");
}

}  // namespace

TEST(Hold, DeclaresInputsAndTheirValuesInsideAComponent) {
  const auto lm = load_model_text(R"(
component C {
  input R[2, 2] = eye(2);
  state x[2] = [1; 2];
  equation der(x) = [0; 0];
  hold s[2] = R' * ([10; 20] - x);
  output s1 = s[1];
}
model m {
  C c(R = [0, -1; 1, 0]);
}
)", "m.bgm", {});
  const auto& s = lm.system;
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].name, "c.s[1]");
  EXPECT_EQ(s.inputs[1].name, "c.s[2]");
  EXPECT_EQ(s.inputs[0].where.line, 6);
  ASSERT_EQ(s.holds.size(), 2u);
  EXPECT_EQ(s.holds[0].input, 0u);
  EXPECT_EQ(s.holds[1].input, 1u);
  // R' ([10; 20] - x) at x = (1, 2): R' = [0, 1; -1, 0], so (18, -9).
  const double y[2] = {1, 2};
  const double in[2] = {0, 0};
  EXPECT_DOUBLE_EQ(bondsim::dae::evaluate(s.pool, s.holds[0].value, 0, y, nullptr, in), 18);
  EXPECT_DOUBLE_EQ(bondsim::dae::evaluate(s.pool, s.holds[1].value, 0, y, nullptr, in), -9);
  // The equations and outputs read the held inputs, not the expression.
  Point p;
  p.y = {{"c.x[1]", 1}, {"c.x[2]", 2}};
  p.inputs = {5, 6};
  EXPECT_DOUBLE_EQ(output_at(s, "c.s1", p), 5);
}

TEST(Hold, Errors) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      load_model_text(text, "m.bgm", {});
    } catch (const bondsim::SourceError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("model m {\n  hold h[3] = [1; 2];\n}")
                .find("m.bgm:2:15: error: found a 2-vector held as h, expected a 3-vector"),
            std::string::npos)
      << error_of("model m {\n  hold h[3] = [1; 2];\n}");
  EXPECT_NE(error_of("model m {\n  hold h = 1;\n  state x = h;\n  equation der(x) = 0;\n}")
                .find("m.bgm:3:13: error: found held value h"),
            std::string::npos)
      << error_of("model m {\n  hold h = 1;\n  state x = h;\n  equation der(x) = 0;\n}");
  EXPECT_NE(error_of("model m {\n  hold = 1;\n}").find("m.bgm:2:8: error: found '=', expected a held value's name"),
            std::string::npos)
      << error_of("model m {\n  hold = 1;\n}");
}
