// The ipc block onto the protocol (bondsim/sinks/ipc_layout.h): units from the send
// names, probes and axes from the receive names, located errors for names that do not
// fit, and which received inputs the equations read (those force restarts).

#include <gtest/gtest.h>

#include "bondsim/dae/analysis.h"
#include "diagnostics/source_error.h"
#include "bondsim/graph/builtins.h"
#include "bondsim/graph/load_model.h"
#include "bondsim/multibody/builtins.h"
#include "bondsim/sinks/ipc_layout.h"

namespace bs = bondsim::sinks;

namespace {

bondsim::dae::IndexOneDae load(const std::string& name) {
  const auto m = bondsim::graph::load_model(std::string(BONDSIM_SOURCE_DIR) + "/tests/cosim/models/" + name, {});
  return bondsim::dae::analyse(m.system);
}

}  // namespace

TEST(CosimIpcLayout, SignalsProbesAndAxesFromTheNames) {
  const auto model = load("spring_ipc.bgm");
  const bs::IpcLayout l = bs::ipc_layout(model);
  ASSERT_EQ(l.signals.size(), 1u);
  EXPECT_EQ(l.signals[0].name, "x1_mm");
  EXPECT_EQ(l.signals[0].unit, "mm");
  ASSERT_EQ(l.probes.size(), 2u);  // Tip (twice), Other
  EXPECT_EQ(l.probes[0], "Tip");
  EXPECT_EQ(l.probes[1], "Other");
  ASSERT_EQ(l.receives.size(), 3u);
  EXPECT_EQ(l.receives[0].probe, 0u);
  EXPECT_EQ(l.receives[0].axis, 0);
  EXPECT_EQ(l.receives[1].probe, 0u);
  EXPECT_EQ(l.receives[1].axis, 2);
  EXPECT_EQ(l.receives[2].probe, 1u);
  EXPECT_EQ(l.receives[2].axis, 1);
  EXPECT_EQ(model.inputs[l.receives[1].input].name, "Tip_z_mm");
}

TEST(CosimIpcLayout, TheModelsOfThePaper) {
  bondsim::multibody::register_multibody_builtins(bondsim::graph::builtin_registry());  // mesh_volume, ...
  for (const char* file : {"models/abb_irb1600.bgm", "models/impact_pendulum.bgm"}) {
    const auto m = bondsim::graph::load_model(std::string(BONDSIM_SOURCE_DIR) + "/" + file, {});
    const auto model = bondsim::dae::analyse(m.system);
    const bs::IpcLayout l = bs::ipc_layout(model);
    for (std::size_t i = 0; i < l.signals.size(); ++i) {
      EXPECT_EQ(l.signals[i].name, "q" + std::to_string(i + 1) + "_rad") << file;
      EXPECT_EQ(l.signals[i].unit, "rad") << file;
    }
    EXPECT_EQ(l.signals.size(), std::string(file).find("irb") != std::string::npos ? 6u : 1u);
    ASSERT_EQ(l.probes.size(), 1u);
    EXPECT_EQ(l.probes[0], "Point1");
    // Point1 only feeds result columns: no exchange needs a restart.
    const std::vector<bool> read = bs::inputs_read_by_equations(model);
    for (bool r : read) EXPECT_FALSE(r) << file;
  }
}

TEST(CosimIpcLayout, InputsReadByEquations) {
  const auto model = load("input_in_equation.bgm");
  const std::vector<bool> read = bs::inputs_read_by_equations(model);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_TRUE(read[0]);
}

TEST(CosimIpcLayout, LocatedErrorsForNamesThatDoNotFit) {
  try {
    (void)bs::ipc_layout(load("bad_send.bgm"));
    FAIL() << "expected an error";
  } catch (const bondsim::SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_send.bgm:7:3: error: found send 'angle' without a unit suffix, expected"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)bs::ipc_layout(load("bad_receive.bgm"));
    FAIL() << "expected an error";
  } catch (const bondsim::SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_receive.bgm:9:13: error: found received 'Point1_x_m', expected "
                                         "PROBE_x_mm, PROBE_y_mm or PROBE_z_mm"),
              std::string::npos)
        << e.what();
  }
}
