// End to end with the real programs: `bondsim run MODEL --with-visual SCRIPT` starts
// `bondsim-visual serve` as a process of its own, they exchange over named pipes, and
//  - every probe point the visualizer returned equals the tip the dynamics' own joint
//    angles of that very row give, to rounding (so there is no time shift: one exchange
//    of delay would differ by the tip's travel in 1 ms, up to millimetres);
//  - it agrees with the dynamics' integrated tip to the model's accuracy;
//  - the frames exist, one per 1/fps of simulated time, and show the bodies.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/cosim/cosim_support.h"
#include "tests/support/irb1600_dh.h"
#include "visual/image/png_codec.h"

namespace ct = bondsim::cosim_test;
namespace bt = bondsim::testing;

namespace {

// The probe against an exact function of the row's joint angles: both sides compute the
// same chain of 4x4 transforms in double, ~10 products of numbers up to ~2000 mm, so
// they agree to rounding: measured 4.5e-13 mm (IRB 1600) and 0 (pendulum).  Bound: ~4x
// that, and a billion times below one exchange's travel (the tip moves up to ~3 mm per
// ms).
constexpr double kSameRowMm = 2e-12;
// The dynamics integrates the bodies' motion; its tip differs from the kinematic one
// by the integration error: measured 1.78e-4 mm for models/abb_irb1600.bgm and 7.3e-7
// mm for models/impact_pendulum.bgm.  Bounds: ~3x those.
constexpr double kIrb1600IntegratedMm = 5e-4;
constexpr double kPendulumIntegratedMm = 2e-6;

// Pixels that differ from the top-left one (the background): a frame that shows the
// bodies has many.
std::size_t drawn_pixels(const bondsim::visual::Image& im) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (im.rgba[im.offset(x, y) + static_cast<std::size_t>(c)] != im.rgba[static_cast<std::size_t>(c)]) {
          ++n;
          break;
        }
  return n;
}

void expect_frames(const std::filesystem::path& dir, std::size_t count) {
  ASSERT_EQ(ct::count_frames(dir), count) << dir;
  for (std::size_t k = 0; k < count; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", k);
    const std::string bytes = ct::slurp(dir / name);
    const auto im = bondsim::visual::decode_png(
        std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), name);
    // At 64x48 the robot or the pendulum covers well over 1 % of the picture.
    EXPECT_GT(drawn_pixels(im), static_cast<std::size_t>(im.width * im.height / 100)) << name;
  }
}

}  // namespace

TEST(CosimEndToEnd, Irb1600ProbeIsTheTipOfTheSameRowAnd625FramesExist) {
  ct::TempDir d;
  auto run = ct::start_bondsim(d, "run",
                               {"run", ct::project_path("models/abb_irb1600"), "--with-visual",
                                ct::project_path("scripts/abb_irb1600_12.scn"), "--frames", d / "frames", "--fps",
                                "25", "--size", "64x48", "--out", d / "r.csv"});
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  EXPECT_NE(run->err().find("exited with status 0"), std::string::npos) << run->err();
  const auto t = bondsim::plot::read_csv(d / "r.csv");
  ASSERT_EQ(t.rows(), 25001u);  // 25 s every 1 ms, each row with its own exchange
  std::size_t q[6];
  for (int i = 0; i < 6; ++i) q[i] = ct::column(t, "q" + std::to_string(i + 1) + "_rad");
  const std::size_t p[3] = {ct::column(t, "Point1_x_mm"), ct::column(t, "Point1_y_mm"), ct::column(t, "Point1_z_mm")};
  const std::size_t tip[3] = {ct::column(t, "tip_x_mm"), ct::column(t, "tip_y_mm"), ct::column(t, "tip_z_mm")};
  double worst_same = 0.0, worst_integrated = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    bt::Irb1600Angles th;
    for (int i = 0; i < 6; ++i) th[static_cast<std::size_t>(i)] = t.columns[q[i]][r];
    const Eigen::Vector3d dh = bt::irb1600_tip(th);
    for (int a = 0; a < 3; ++a) {
      worst_same = std::max(worst_same, std::fabs(t.columns[p[a]][r] - dh[a]));
      worst_integrated = std::max(worst_integrated, std::fabs(t.columns[p[a]][r] - t.columns[tip[a]][r]));
    }
  }
  EXPECT_LT(worst_same, kSameRowMm);
  EXPECT_LT(worst_integrated, kIrb1600IntegratedMm);
  expect_frames(d / "frames", 625);
}

// Both pendulum scripts (primitives V1, CAD parts V2) against the rod's tip at the row's
// angle, (-1000 sin q, 1000 cos q, 0) mm in the model frame.
TEST(CosimEndToEnd, PendulumV1AndV2ProbeIsTheRodTipOfTheSameRow) {
  for (const char* script : {"scripts/impact_pendulum_v1.scn", "scripts/impact_pendulum_v2.scn"}) {
    ct::TempDir d;
    auto run = ct::start_bondsim(d, "run",
                                 {"run", ct::project_path("models/impact_pendulum"), "--with-visual",
                                  ct::project_path(script), "--frames", d / "frames", "--size", "64x48", "--out",
                                  d / "r.csv"});
    ASSERT_EQ(run->exit_code(), 0) << script << "\n" << run->err();
    const auto t = bondsim::plot::read_csv(d / "r.csv");
    ASSERT_EQ(t.rows(), 1001u) << script;
    const std::size_t phi = ct::column(t, "phi_rad");
    const std::size_t px = ct::column(t, "Point1_x_mm"), py = ct::column(t, "Point1_y_mm"),
                      pz = ct::column(t, "Point1_z_mm");
    const std::size_t tx = ct::column(t, "tip_x_mm"), ty = ct::column(t, "tip_y_mm");
    double worst_same = 0.0, worst_integrated = 0.0, swing = 0.0;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const double a = t.columns[phi][r];
      worst_same = std::max({worst_same, std::fabs(t.columns[px][r] + 1000.0 * std::sin(a)),
                             std::fabs(t.columns[py][r] - 1000.0 * std::cos(a)), std::fabs(t.columns[pz][r])});
      worst_integrated = std::max({worst_integrated, std::fabs(t.columns[px][r] - t.columns[tx][r]),
                                   std::fabs(t.columns[py][r] - t.columns[ty][r])});
      swing = std::max(swing, t.columns[px][r]);
    }
    EXPECT_LT(worst_same, kSameRowMm) << script;
    EXPECT_LT(worst_integrated, kPendulumIntegratedMm) << script;
    // The rod falls towards +x to the ground (x = 173.648 mm): the script's angles are
    // negative, as the model sends them.
    EXPECT_GT(swing, 170.0) << script;
    expect_frames(d / "frames", 25);
  }
}

// The frames of a live run equal those `bondsim-visual render --trajectory` makes from
// its results CSV afterwards with the same camera, byte for byte: frame k shows the
// state at k / fps, interpolated between the exchanges around it like the CSV's rows.
TEST(CosimEndToEnd, LiveFramesEqualTheRenderedTrajectory) {
  ct::TempDir d;
  const std::vector<std::string> camera{"--size", "80x60", "--distance", "5000", "--target", "0,800,0",
                                        "--azimuth", "20", "--elevation", "15"};
  std::vector<std::string> args{"run", ct::project_path("models/abb_irb1600"), "--t-end", "2", "--with-visual",
                                ct::project_path("scripts/abb_irb1600_12.scn"), "--frames", d / "live", "--fps", "25",
                                "--out", d / "r.csv"};
  for (std::size_t i = 0; i < camera.size(); i += 2) {
    if (camera[i] == "--size") {
      args.insert(args.end(), {"--size", camera[i + 1]});
    } else {
      args.push_back("--visual-option=" + camera[i]);
      args.push_back("--visual-option=" + camera[i + 1]);
    }
  }
  auto run = ct::start_bondsim(d, "run", args);
  ASSERT_EQ(run->exit_code(), 0) << run->err();
  std::vector<std::string> render{ct::visual_exe(), "render", ct::project_path("scripts/abb_irb1600_12.scn"),
                                  "--trajectory", d / "r.csv", "--frames", d / "rendered"};
  render.insert(render.end(), camera.begin(), camera.end());
  ct::Process r(render, d / "render.out", d / "render.err");
  ASSERT_EQ(r.exit_code(), 0) << r.err();
  // 2 s at 25 fps: frames at 0 .. 1.96 s, live and rendered ([0, t_last) both).
  ASSERT_EQ(ct::count_frames(d / "live"), 50u);
  ASSERT_EQ(ct::count_frames(d / "rendered"), 50u);
  for (std::size_t k = 0; k < 50; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", k);
    EXPECT_EQ(ct::slurp(d.path() / "live" / name), ct::slurp(d.path() / "rendered" / name)) << name;
  }
}
