// Contact between two moving bodies from the geometry, end to end with the real programs:
// models/examples/tilting_deck.bgm (BodyManifoldContact driven by the contact pair Deck,
// a free box against a deck that a driven joint rocks) co-simulated with `bondsim-visual
// serve` of models/examples/tilting_deck.scn, against
// tests/cosim/models/tilting_deck_corners.bgm, each corner against the deck's moving top
// plane written by hand, run alone.  The first 0.2 s: the free fall, the flat landing
// on the moving deck at 0.071 s (where the restart after the exchange had failed), the
// box carried by friction and sliding once the tilt passes atan(mu) (t ~ 0.1 s).  The
// whole second takes ~20,000 restarts (one per exchange) and a minute of wall time on a
// loaded machine: measured by hand (docs/contact.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kDeckModel = ct::project_path("models/examples/tilting_deck.bgm");
const std::string kDeckScript = ct::project_path("models/examples/tilting_deck.scn");
const std::string kCornersModel = ct::project_path("tests/cosim/models/tilting_deck_corners.bgm");

}  // namespace

TEST(CosimTiltingDeck, LandsAndSlidesAsTheCornerModel) {
  ct::TempDir d;
  auto gp = ct::start_bondsim(d, "geometry",
                              {"run", kDeckModel, "--with-visual", kDeckScript, "--t-end", "0.2", "--klu-pivots", "every", "--out", d / "g.csv"});
  auto cp = ct::start_bondsim(d, "corners", {"run", kCornersModel, "--t-end", "0.2", "--out", d / "c.csv"});
  ASSERT_EQ(gp->exit_code(), 0) << gp->err();
  ASSERT_EQ(cp->exit_code(), 0) << cp->err();
  const bondsim::plot::CsvTable g = bondsim::plot::read_csv(d / "g.csv"), c = bondsim::plot::read_csv(d / "c.csv");
  ASSERT_EQ(g.rows(), 201u);
  ASSERT_EQ(c.rows(), 201u);
  double worst = 0.0;
  for (const char* name : {"x_m", "y_m", "z_m", "corner_x_m", "corner_y_m", "corner_z_m"}) {
    const std::size_t gi = ct::column(g, name), ci = ct::column(c, name);
    for (std::size_t i = 0; i < g.rows(); ++i)
      worst = std::max(worst, std::fabs(g.columns[gi][i] - c.columns[ci][i]));
  }
  // Measured 5.5e-5 m (the same with rtol 5e-11), at 0.2 s while sliding: the landing's
  // points enter the manifold up to one exchange (0.05 ms) late and leave a small
  // velocity offset that sliding friction keeps.  The bound for the falling box.
  std::printf("tilting deck: max position difference over 0.2 s %.3e m\n", worst);
  EXPECT_LT(worst, 1e-4);
  // It lands flat (the whole manifold) and slides down the deck: 17 mm from 0.1 s to 0.2 s.
  const std::size_t points = ct::column(g, "Deck_points"), y = ct::column(g, "y_m");
  EXPECT_EQ(*std::max_element(g.columns[points].begin(), g.columns[points].end()), 4.0);
  EXPECT_GT(std::fabs(g.columns[y][200] - g.columns[y][100]), 0.01);
  // The deck's normal force once the landing has settled (from 0.1 s): measured within
  // 2.1e-3 N of the corner model's (about 8.5 N).
  const std::size_t gf = ct::column(g, "normal_force_N"), cf = ct::column(c, "normal_force_N");
  double force = 0.0;
  for (std::size_t i = 100; i < g.rows(); ++i) force = std::max(force, std::fabs(g.columns[gf][i] - c.columns[cf][i]));
  EXPECT_LT(force, 1e-2);
}
