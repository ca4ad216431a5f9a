// Contacts end to end with the real programs: `bondsim run` of a model whose ipc block
// has `receive contact Tip;`, with `bondsim-visual serve` of
// scripts/impact_pendulum_v1_contact.scn as its child, over named pipes.  Every row's
// received contact is checked against the closed form of the rod's end disc against the
// ground face, computed from that row's own joint angle; without a visualizer the run
// is refused at the `receive contact` statement unless --without-contacts is given (the
// columns then NaN); a scene without the pair refuses the run, naming it.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kModel = ct::project_path("tests/cosim/models/pendulum_contact_sweep.bgm");
const std::string kScript = ct::project_path("scripts/impact_pendulum_v1_contact.scn");

// The scene (scripts/impact_pendulum_v1_contact.scn): joint 1 turns the rod about z;
// its axis is u = (-sin phi, cos phi, 0), its tip (Point1) 1000 mm along it, its end
// disc of radius 10.84 mm; the ground's face is x = 173.648 mm.  The disc's extreme
// point in +x is tip + r (cos phi, sin phi, 0), so the signed distance is the face's x
// minus tip_x + r sqrt(1 - u_x^2).
constexpr double kGroundX = 173.648, kRadius = 10.84, kRod = 1000.0;

struct ClosedForm {
  double d, ax, ay;
};
ClosedForm closed_form(double phi) {
  const double tip_x = -kRod * std::sin(phi), tip_y = kRod * std::cos(phi);
  const double ux = -std::sin(phi);
  return {kGroundX - (tip_x + kRadius * std::sqrt(1.0 - ux * ux)), tip_x + kRadius * std::cos(phi),
          tip_y + kRadius * std::sin(phi)};
}

const char* const kContactColumns[] = {"Tip_d_mm",  "Tip_ax_mm", "Tip_ay_mm", "Tip_az_mm",
                                        "Tip_bx_mm", "Tip_by_mm", "Tip_bz_mm", "Tip_nx",
                                        "Tip_ny",    "Tip_nz",    "Tip_points"};

}  // namespace

TEST(CosimContacts, ReceivedDistanceIsTheClosedFormOfTheSameRow) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run", {"run", kModel, "--with-visual", kScript, "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 101u);
  const std::size_t phi = ct::column(t, "phi_rad"), dist = ct::column(t, "Tip_d_mm");
  const std::size_t ax = ct::column(t, "Tip_ax_mm"), ay = ct::column(t, "Tip_ay_mm");
  const std::size_t bx = ct::column(t, "Tip_bx_mm"), nx = ct::column(t, "Tip_nx"), ny = ct::column(t, "Tip_ny");
  const std::size_t nz = ct::column(t, "Tip_nz"), points = ct::column(t, "Tip_points");
  double worst_d = 0.0, worst_a = 0.0, worst_normal = 0.0;
  std::size_t apart = 0, touching = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const ClosedForm c = closed_form(t.columns[phi][r]);
    worst_d = std::max(worst_d, std::fabs(t.columns[dist][r] - c.d));
    const double n = t.columns[points][r];
    EXPECT_GE(n, 1.0) << "row " << r;
    EXPECT_LE(n, 16.0) << "row " << r;
    if (c.d > 0.0) {
      ++apart;
      EXPECT_EQ(n, 1.0) << "apart: the nearest points only, row " << r;
      // Apart, the witness points and the normal are those of the closed form too.
      worst_a = std::max({worst_a, std::fabs(t.columns[ax][r] - c.ax), std::fabs(t.columns[ay][r] - c.ay),
                          std::fabs(t.columns[bx][r] - kGroundX)});
      worst_normal = std::max({worst_normal, std::fabs(t.columns[nx][r] - 1.0), std::fabs(t.columns[ny][r]),
                               std::fabs(t.columns[nz][r])});
    } else {
      ++touching;
    }
  }
  EXPECT_GT(apart, 50u);
  EXPECT_GT(touching, 5u) << "the sweep goes past first contact";
  // Measured over these 101 rows: |d - closed form| 4.6e-10 mm, witness points 4.1e-12 mm,
  // normal 1.3e-9 (at the closest row apart, a 0.18 mm gap: the normal is the distance
  // solver's direction, converged to its 1e-9 tolerance).  The distance is held to the
  // contact queries' 1e-6 mm; the points to 1e-9 mm; the normal to 1e-8, the solver's
  // tolerance with room for its last step.  The wire and the CSV (shortest exact form,
  // to_chars) carry every double bit for bit, so the transport adds nothing.
  EXPECT_LT(worst_d, 1e-6) << "worst |d - closed form| over the rows, mm";
  EXPECT_LT(worst_a, 1e-9) << "worst witness point error while apart, mm";
  EXPECT_LT(worst_normal, 1e-8) << "worst normal error while apart";
}

// Without a visualizer the contact would give no force: refused, at the statement.
TEST(CosimContacts, WithoutAVisualizerTheRunIsRefusedAtTheContactStatement) {
  ct::TempDir d;
  std::ofstream(d / "r.csv") << "earlier results\n";
  auto run = ct::start_bondsim(d, "run", {"run", kModel, "--out", d / "r.csv"});
  EXPECT_EQ(run->exit_code(), 1);
  EXPECT_NE(run->err().find(kModel + ":13:21: error: found 'receive contact Tip;' with no visualizer to answer "
                                     "it, expected --with-visual SCRIPT or --visual"),
            std::string::npos)
      << run->err();
  EXPECT_NE(run->err().find("--without-contacts"), std::string::npos) << run->err();
  EXPECT_EQ(ct::slurp(d / "r.csv"), "earlier results\n") << "refused before the results file is made";
}

TEST(CosimContacts, WithoutContactsAskedForTheContactColumnsAreNaN) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run", {"run", kModel, "--without-contacts", "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 101u);
  for (const char* name : kContactColumns) {
    const std::size_t c = ct::column(t, name);
    for (std::size_t r = 0; r < t.rows(); ++r) ASSERT_TRUE(std::isnan(t.columns[c][r])) << name << " row " << r;
  }
  // The flag is for a run without a visualizer only.
  auto both = ct::start_bondsim(d, "both", {"run", kModel, "--without-contacts", "--with-visual", kScript, "--out",
                                            d / "b.csv"});
  EXPECT_NE(both->exit_code(), 0);
  EXPECT_NE(both->err().find("--with-visual excludes --without-contacts"), std::string::npos) << both->err();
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

TEST(CosimContacts, AModelWithoutContactReceivesIsServedByAContactSceneAsBefore) {
  // The paper's pendulum asks for no pair: a version-1 session with the contact scene.
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run",
                               {"run", ct::project_path("models/impact_pendulum"), "--t-end", "0.2", "--with-visual",
                                kScript, "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 201u);
  EXPECT_EQ(t.find("Tip_d_mm"), t.names.size()) << "no contact columns";
  const std::size_t phi = ct::column(t, "phi_rad"), px = ct::column(t, "Point1_x_mm");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    // As CosimEndToEnd checks with the scripts of the paper (same-row bound there).
    ASSERT_LT(std::fabs(t.columns[px][r] + kRod * std::sin(t.columns[phi][r])), 1e-9) << "row " << r;
  }
}
