// Contacts end to end with the real programs: `bondsim run` of a model whose ipc block
// has `receive contact Tip;`.  Without a visualizer the columns are NaN; a scene without
// the pair refuses the run, naming it.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kModel = ct::project_path("tests/cosim/models/pendulum_contact_sweep.bgm");

const char* const kContactColumns[] = {"Tip_d_mm",  "Tip_ax_mm", "Tip_ay_mm", "Tip_az_mm",
                                        "Tip_bx_mm", "Tip_by_mm", "Tip_bz_mm", "Tip_nx",
                                        "Tip_ny",    "Tip_nz",    "Tip_points"};

}  // namespace

TEST(CosimContacts, WithoutAVisualizerTheContactColumnsAreNaN) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run", {"run", kModel, "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 101u);
  for (const char* name : kContactColumns) {
    const std::size_t c = ct::column(t, name);
    for (std::size_t r = 0; r < t.rows(); ++r) ASSERT_TRUE(std::isnan(t.columns[c][r])) << name << " row " << r;
  }
}

TEST(CosimContacts, ASceneWithoutThePairRefusesTheRunByName) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run",
                               {"run", kModel, "--with-visual", ct::project_path("scripts/impact_pendulum_v1.scn"),
                                "--out", d / "r.csv"});
  EXPECT_EQ(run->exit_code(), 1);
  EXPECT_NE(run->err().find("contact pair 'Tip' is not declared by"), std::string::npos) << run->err();
  EXPECT_NE(run->err().find("expected one of: (none)"), std::string::npos) << run->err();
}
