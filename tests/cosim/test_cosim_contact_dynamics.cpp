// The dynamics of contacts from the geometry, end to end with the real programs:
// models/impact_pendulum_contact.bgm (GeometryContact driven by the contact pair Tip)
// co-simulated with `bondsim-visual serve`, against models/impact_pendulum.bgm with its
// PlaneContact on the same rim point (contact_offset = 0.01084) run alone.  The angle
// over the whole second with all five bounces, the instant of first contact, the energy
// through every impact, friction against slip, and a visualizer lost during contact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cosim/cosim_support.h"

namespace ct = bondsim::cosim_test;

namespace {

const std::string kContactModel = ct::project_path("models/impact_pendulum_contact.bgm");
const std::string kPlaneModel = ct::project_path("models/impact_pendulum.bgm");
const std::string kV1Script = ct::project_path("scripts/impact_pendulum_v1_contact.scn");
// The V1 contact scene with the ground block centred on z = 0: the rim meets the inside
// of the face (the V1 block's face ends at z = 0, the rim's own z; see the file).
const std::string kFaceScript = ct::project_path("tests/cosim/models/impact_pendulum_face_contact.scn");

// The event times of a `bondsim run --events` file (t_s, then the relation's text).
std::vector<double> event_times(const ct::fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> t;
  std::getline(in, line);  // header
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  return t;
}

struct Runs {
  bondsim::plot::CsvTable contact, plane;
  std::vector<double> contact_events, plane_events;
};

Runs run_both(const ct::TempDir& d, const std::string& script, const std::vector<std::string>& sets = {}) {
  Runs r;
  std::vector<std::string> c_args{"run", kContactModel, "--with-visual", script, "--out", d / "c.csv", "--events",
                                  d / "c_events.csv"};
  std::vector<std::string> p_args{"run", kPlaneModel, "--set", "contact_offset=0.01084", "--out", d / "p.csv",
                                  "--events", d / "p_events.csv"};
  for (const std::string& s : sets) {
    c_args.insert(c_args.end(), {"--set", s});
    p_args.insert(p_args.end(), {"--set", s});
  }
  auto c = ct::start_bondsim(d, "contact", c_args);
  auto p = ct::start_bondsim(d, "plane", p_args);
  EXPECT_EQ(c->exit_code(), 0) << c->err();
  EXPECT_EQ(p->exit_code(), 0) << p->err();
  r.contact = bondsim::plot::read_csv(d / "c.csv");
  r.plane = bondsim::plot::read_csv(d / "p.csv");
  r.contact_events = event_times(d / "c_events.csv");
  r.plane_events = event_times(d / "p_events.csv");
  return r;
}

// Rows where the rod is in contact, grouped into impacts [first, last].
std::vector<std::pair<std::size_t, std::size_t>> impacts(const bondsim::plot::CsvTable& t) {
  const std::size_t fn = ct::column(t, "normal_force_N"), pen = ct::column(t, "penetration_mm");
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const bool in = t.columns[fn][r] > 0.0 || t.columns[pen][r] > 0.0;
    if (!in) continue;
    if (!out.empty() && out.back().second + 1 == r)
      out.back().second = r;
    else
      out.push_back({r, r});
  }
  return out;
}

}  // namespace

TEST(CosimContactDynamics, BouncesAsThePlaneModelOnTheSameRimPoint) {
  ct::TempDir d;
  const Runs r = run_both(d, kFaceScript);
  ASSERT_EQ(r.contact.rows(), 1001u);
  ASSERT_EQ(r.plane.rows(), 1001u);
  const std::size_t pc = ct::column(r.contact, "phi_rad"), pp = ct::column(r.plane, "phi_rad");
  double worst = 0.0;
  for (std::size_t i = 0; i < r.contact.rows(); ++i)
    worst = std::max(worst, std::fabs(r.contact.columns[pc][i] - r.plane.columns[pp][i]));
  // Measured: 1.4e-8 rad over the second (rtol 1e-10; the tracked point is re-anchored
  // to the geometry's, from the joint angle, while the plane model's is integrated).
  EXPECT_LT(worst, 1e-6);
  const auto ic = impacts(r.contact), ip = impacts(r.plane);
  EXPECT_EQ(ic.size(), 5u) << "every bounce of the second";
  EXPECT_EQ(ic, ip) << "the same rows in contact";
  // First contact: the first event of each run (k d + c d' > 0 on the rim).  Measured
  // 8.5e-10 s apart: both root-find the same relation on the same point.
  ASSERT_FALSE(r.contact_events.empty());
  ASSERT_FALSE(r.plane_events.empty());
  EXPECT_NEAR(r.contact_events.front(), r.plane_events.front(), 1e-6);
  EXPECT_NEAR(r.contact_events.front(), 0.14917787, 1e-7) << "the plane model's own first contact";
}

// Hunt-Crossley (k d^1.5 (1 + D d'), k = 1e8 N/m^1.5, D = 0.3 s/m) in both models.
TEST(CosimContactDynamics, HuntCrossleyBouncesAsThePlaneModel) {
  ct::TempDir d;
  const Runs r =
      run_both(d, kFaceScript, {"ground.hunt_crossley=1", "ground.D=0.3", "k_contact=1e8"});
  ASSERT_EQ(r.contact.rows(), 1001u);
  ASSERT_EQ(r.plane.rows(), 1001u);
  const std::size_t pc = ct::column(r.contact, "phi_rad"), pp = ct::column(r.plane, "phi_rad");
  const std::size_t e = ct::column(r.contact, "energy_J");
  double worst = 0.0;
  for (std::size_t i = 0; i < r.contact.rows(); ++i)
    worst = std::max(worst, std::fabs(r.contact.columns[pc][i] - r.plane.columns[pp][i]));
  EXPECT_LT(worst, 1e-6);  // measured 7.7e-9 rad
  EXPECT_EQ(impacts(r.contact).size(), 9u) << "the plane model's: measured 9 runs of contact rows";
  EXPECT_EQ(impacts(r.contact), impacts(r.plane));
  ASSERT_FALSE(r.contact_events.empty());
  ASSERT_FALSE(r.plane_events.empty());
  EXPECT_NEAR(r.contact_events.front(), r.plane_events.front(), 1e-6);  // measured 8.5e-10 s
  // With its elastic energy k d^2.5 / 2.5 counted the total never grows (measured 1.9e-10 J a row).
  for (std::size_t i = 1; i < r.contact.rows(); ++i)
    EXPECT_LE(r.contact.columns[e][i], r.contact.columns[e][i - 1] + 1e-9) << "row " << i;
}

TEST(CosimContactDynamics, EnergyNeverGrowsAndFrictionOpposesSlip) {
  ct::TempDir d;
  const Runs r = run_both(d, kFaceScript);
  const auto& t = r.contact;
  ASSERT_EQ(t.rows(), 1001u);
  const std::size_t e = ct::column(t, "energy_J"), fy = ct::column(t, "friction_y_N");
  const std::size_t sy = ct::column(t, "slip_y_mps"), fn = ct::column(t, "normal_force_N");
  // Row to row the total (kinetic + potential + elastic) never grows beyond the
  // integration error: measured at most 2.0e-10 J a row, in free flight.
  for (std::size_t i = 1; i < t.rows(); ++i) EXPECT_LE(t.columns[e][i], t.columns[e][i - 1] + 1e-9) << "row " << i;
  // Through every impact it drops (damping and friction): measured 0.056 to 0.247 J.
  for (const auto& [first, last] : impacts(t)) {
    ASSERT_GT(first, 0u);
    ASSERT_LT(last + 1, t.rows());
    EXPECT_LT(t.columns[e][last + 1], t.columns[e][first - 1] - 0.01) << "impact at row " << first;
  }
  std::size_t slipping = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    EXPECT_LE(t.columns[fy][i] * t.columns[sy][i], 0.0) << "row " << i;
    if (t.columns[fn][i] > 0.0 && t.columns[sy][i] != 0.0) {
      ++slipping;
      EXPECT_LT(t.columns[fy][i] * t.columns[sy][i], 0.0) << "row " << i;
      // Regularised Coulomb: |ft| = mu fn |vt| / sqrt(vt^2 + v_slip^2) <= mu fn.
      EXPECT_LE(std::fabs(t.columns[fy][i]), 0.3 * t.columns[fn][i] * (1 + 1e-12)) << "row " << i;
    }
  }
  EXPECT_GE(slipping, 5u) << "rows in contact with the rim sliding";
}

// The V1 scene itself, where the rim enters the block exactly on its edge z = 0: the
// geometry's penetration there is the exact support-function minimum (docs/contact.md),
// so the whole second follows the plane model as on the face scene above.
TEST(CosimContactDynamics, V1SceneBouncesAsThePlaneModel) {
  ct::TempDir d;
  const Runs r = run_both(d, kV1Script);
  ASSERT_EQ(r.contact.rows(), 1001u);
  ASSERT_FALSE(r.contact_events.empty());
  ASSERT_FALSE(r.plane_events.empty());
  EXPECT_NEAR(r.contact_events.front(), r.plane_events.front(), 1e-6);
  const std::size_t pc = ct::column(r.contact, "phi_rad"), pp = ct::column(r.plane, "phi_rad");
  double worst = 0.0;
  for (std::size_t i = 0; i < r.contact.rows(); ++i)
    worst = std::max(worst, std::fabs(r.contact.columns[pc][i] - r.plane.columns[pp][i]));
  std::printf("V1 scene: max |phi - phi_plane| over 1 s %.3e rad\n", worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(impacts(r.contact), impacts(r.plane)) << "the same rows in contact";
}

namespace {

pid_t visualizer_pid(const std::string& err) {
  const auto at = err.find("started bondsim-visual (pid ");
  if (at == std::string::npos) return -1;
  return static_cast<pid_t>(std::stol(err.substr(at + 28)));
}

double time_in(const std::string& text, const std::string& after) {
  const auto at = text.find(after);
  if (at == std::string::npos) return -1.0;
  return std::stod(text.substr(at + after.size()));
}

// Starts the contact pendulum for 5 s on the V1 scene and kills its visualizer once the
// CSV holds the rows up to t = 2 s (a condition: lock-step, the rows after it wait for
// the visualizer's answers): the rod has been resting on the ground since t = 1.64 s
// (measured), so the loss lands during contact (checked from the rows afterwards).
std::unique_ptr<ct::Process> lose_visual_in_contact(const ct::TempDir& d, const std::string& on_loss) {
  auto run = ct::start_bondsim(d, "run",
                               {"run", kContactModel, "--t-end", "5", "--with-visual", kV1Script, "--visual-timeout",
                                "60", "--on-visual-loss", on_loss, "--out", d / "r.csv"});
  EXPECT_TRUE(ct::wait_for_csv_rows(*run, d / "r.csv", 2001, ct::milliseconds(60000))) << run->err();
  const pid_t visual = visualizer_pid(run->err());
  EXPECT_GT(visual, 0) << run->err();
  if (visual > 0) ::kill(visual, SIGKILL);
  return run;
}

}  // namespace

TEST(CosimContactDynamics, VisualizerLostInContactStopsTheRun) {
  ct::TempDir d;
  auto run = lose_visual_in_contact(d, "stop");
  EXPECT_EQ(run->exit_code(ct::milliseconds(60000)), 1) << run->err();
  const std::string err = run->err();
  EXPECT_NE(err.find("error: lost the visualizer at t = "), std::string::npos) << err;
  const double lost_at = time_in(err, "lost the visualizer at t = ");
  EXPECT_GT(lost_at, 2.0) << err;
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_GT(t.rows(), 2000u);
  // In contact when it was lost (resting from 1.64 s: every row from 1.7 s on has a force).
  const std::size_t fn = ct::column(t, "normal_force_N"), dist = ct::column(t, "Tip_d_mm");
  for (std::size_t r = 1700; r < t.rows(); ++r) {
    EXPECT_GT(t.columns[fn][r], 0.0) << "row " << r;
    EXPECT_TRUE(std::isfinite(t.columns[dist][r])) << "row " << r;
  }
}

// Continuing without the visualizer: the received columns are NaN from the loss on, and
// the contact keeps the witness point of the last answer, tracked with the rod: the force
// goes on (the rod keeps resting on the ground), it does not drop to zero.
TEST(CosimContactDynamics, VisualizerLostInContactAndTheRunContinues) {
  ct::TempDir d;
  auto run = lose_visual_in_contact(d, "continue");
  ASSERT_EQ(run->exit_code(ct::milliseconds(60000)), 0) << run->err();
  const std::string err = run->err();
  EXPECT_NE(err.find("warning: lost the visualizer at t = "), std::string::npos) << err;
  const double lost_at = time_in(err, "lost the visualizer at t = ");
  EXPECT_GT(lost_at, 2.0) << err;
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 5001u);
  const std::size_t fn = ct::column(t, "normal_force_N"), dist = ct::column(t, "Tip_d_mm");
  const std::size_t pen = ct::column(t, "penetration_mm"), phi = ct::column(t, "phi_rad");
  const auto lost_row = static_cast<std::size_t>(std::lround(lost_at * 1000.0));
  const double resting = t.columns[phi][lost_row - 1];
  for (std::size_t r = lost_row; r < t.rows(); ++r) {
    EXPECT_TRUE(std::isnan(t.columns[dist][r])) << "row " << r;
    EXPECT_GT(t.columns[fn][r], 0.0) << "row " << r;
    EXPECT_GT(t.columns[pen][r], 0.0) << "row " << r;
    // Resting: measured within 6.3e-11 rad of the angle at the loss (a loss at 3.57 s).
    EXPECT_NEAR(t.columns[phi][r], resting, 1e-6) << "row " << r;
  }
}
