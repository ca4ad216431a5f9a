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

}  // namespace
