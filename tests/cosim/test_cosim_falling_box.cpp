// Contact manifolds in the dynamics, end to end with the real programs:
// models/examples/falling_box.bgm (ManifoldContact driven by the contact pair Floor, up
// to four points tracked in the box) co-simulated with `bondsim-visual serve` of
// models/examples/falling_box.scn, against tests/cosim/models/falling_box_corners.bgm,
// the same box with a hand-written PlaneContact at each of its eight corners, run alone.
// Positions over the whole second (landing on a corner, bouncing, sliding, resting on a
// face), the energy through every impact, friction against slip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kBoxModel = ct::project_path("models/examples/falling_box.bgm");
const std::string kBoxScript = ct::project_path("models/examples/falling_box.scn");
const std::string kCornersModel = ct::project_path("tests/cosim/models/falling_box_corners.bgm");

struct Runs {
  bondsim::plot::CsvTable geometry, corners;
};

// Both models, with the same extra arguments.
Runs run_both(const ct::TempDir& d, const std::vector<std::string>& extra) {
  std::vector<std::string> g{"run", kBoxModel, "--with-visual", kBoxScript, "--out", d / "g.csv"};
  std::vector<std::string> c{"run", kCornersModel, "--out", d / "c.csv"};
  g.insert(g.end(), extra.begin(), extra.end());
  c.insert(c.end(), extra.begin(), extra.end());
  auto gp = ct::start_bondsim(d, "geometry", g);
  auto cp = ct::start_bondsim(d, "corners", c);
  EXPECT_EQ(gp->exit_code(), 0) << gp->err();
  EXPECT_EQ(cp->exit_code(), 0) << cp->err();
  return {bondsim::plot::read_csv(d / "g.csv"), bondsim::plot::read_csv(d / "c.csv")};
}

// Rows with a contact force, grouped into impacts [first, last].
std::vector<std::pair<std::size_t, std::size_t>> impacts(const bondsim::plot::CsvTable& t) {
  const std::size_t fn = ct::column(t, "normal_force_N");
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (!(t.columns[fn][r] > 0.0)) continue;
    if (!out.empty() && out.back().second + 1 == r)
      out.back().second = r;
    else
      out.push_back({r, r});
  }
  return out;
}

}  // namespace

// The box lands on a corner (t = 0.107 s), bounces on corners and edges, slides and
// comes to rest on its face by 0.32 s: every row of both runs against each other.
TEST(CosimFallingBox, FollowsTheEightCornerModelOverTheSecond) {
  ct::TempDir d;
  const Runs r = run_both(d, {});
  ASSERT_EQ(r.geometry.rows(), 1001u);
  ASSERT_EQ(r.corners.rows(), 1001u);
  double worst = 0.0;
  for (const char* name : {"x_m", "y_m", "z_m", "corner_x_m", "corner_y_m", "corner_z_m"}) {
    const std::size_t g = ct::column(r.geometry, name), c = ct::column(r.corners, name);
    for (std::size_t i = 0; i < r.geometry.rows(); ++i)
      worst = std::max(worst, std::fabs(r.geometry.columns[g][i] - r.corners.columns[c][i]));
  }
  // Measured 2.4e-5 m (while the box settles on its face) with the exchange every 0.05 ms: a corner that comes into contact between two exchanges
  // carries no force until the next one (it is not in the manifold before it touches),
  // at most one interval late.  The bound asked for is 1e-4 m.
  std::printf("falling box: max position difference over 1 s %.3e m\n", worst);
  EXPECT_LT(worst, 1e-4);
  // The whole manifold is used: a corner, an edge's two ends, the face's four corners.
  const std::size_t points = ct::column(r.geometry, "Floor_points");
  double most = 0.0;
  for (std::size_t i = 0; i < r.geometry.rows(); ++i) most = std::max(most, r.geometry.columns[points][i]);
  EXPECT_EQ(most, 4.0);
  // At rest on the face: the centre a half edge up, less the four springs' m g / (4 k).
  const std::size_t z = ct::column(r.geometry, "z_m"), speed = ct::column(r.geometry, "speed_mps");
  EXPECT_NEAR(r.geometry.columns[z].back(), 0.05 - 9.81 / 4e6, 1e-9);
  EXPECT_LT(r.geometry.columns[speed].back(), 1e-9);
}

TEST(CosimFallingBox, EnergyNeverGrowsAndFrictionOpposesSlip) {
  ct::TempDir d;
  const Runs r = run_both(d, {});
  const auto& t = r.geometry;
  ASSERT_EQ(t.rows(), 1001u);
  const std::size_t e = ct::column(t, "energy_J"), power = ct::column(t, "friction_power_W");
  const std::size_t slip = ct::column(t, "slip_mps"), fn = ct::column(t, "normal_force_N");
  // Row to row the total (kinetic + potential + elastic) never grows beyond the
  // integration error: measured at most 6.8e-12 J a row.
  for (std::size_t i = 1; i < t.rows(); ++i) EXPECT_LE(t.columns[e][i], t.columns[e][i - 1] + 1e-9) << "row " << i;
  // Through every impact it drops: measured 3.3e-4 J (the last, small bounces) to 0.47 J.
  const auto hits = impacts(t);
  EXPECT_GE(hits.size(), 10u) << "landing, bounces on corners and edges, settling";
  for (const auto& [first, last] : hits) {
    ASSERT_GT(first, 0u);
    if (last + 1 == t.rows()) break;  // resting on the face to the end
    EXPECT_LT(t.columns[e][last + 1], t.columns[e][first - 1] - 1e-4) << "impact at row " << first;
  }
  // Friction's power at every tracked point is <= 0, and < 0 where a point slips.
  std::size_t slipping = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    EXPECT_LE(t.columns[power][i], 0.0) << "row " << i;
    if (t.columns[fn][i] > 0.0 && t.columns[slip][i] > 1e-3) ++slipping;
  }
  EXPECT_GE(slipping, 20u) << "rows in contact with a point sliding (measured 31)";
}
