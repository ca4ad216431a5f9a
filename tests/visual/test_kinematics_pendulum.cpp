// Kinematics of the paper's pendulum scripts (Tables 1 and 2): at pose phi the probe,
// reported in the system frame, is the rod's tip 1000 mm along the rod, i.e.
// Rz(phi) (0, 1000, 0); in V1 the probe sits exactly at the end of the rod's geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/visual/script_files.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// One rotation of a 1000 mm vector: rounding ~1e-13 mm.
constexpr double kTolMm = 1e-9;

void expect_tip_follows_rod(const bv::Scene& s) {
  ASSERT_EQ(s.probes.size(), 1u);
  for (double deg = -180; deg <= 180; deg += 7.5) {
    const double phi = deg * kDeg;
    const Eigen::Vector3d tip = bv::probe_coordinates(s, bv::pose_from_script_units(s, {deg})).at(0);
    const Eigen::Vector3d expected(-1000 * std::sin(phi), 1000 * std::cos(phi), 0);
    EXPECT_LT((tip - expected).norm(), kTolMm) << deg << " deg";
    EXPECT_NEAR(tip.norm(), 1000.0, kTolMm);
  }
  // phi = -10 deg (80 deg from the vertical, Section 4.1): the tip reaches the Ground's
  // top face at x = 173.648 mm (= 1000 sin 10 deg to the 3 decimals the script gives).
  const Eigen::Vector3d hit = bv::probe_coordinates(s, bv::pose_from_script_units(s, {-10})).at(0);
  EXPECT_NEAR(hit.x(), 173.648, 5e-4);
}

}  // namespace

TEST(KinematicsPendulum, V1ProbeIsTheRodTip) {
  bv::BuildOptions o;
  o.env_parts = "";
  const bv::Scene s = bv::load_scene(bt::paper_script("impact_pendulum_v1.scn"), o);
  expect_tip_follows_rod(s);
  // The rod (first mesh of body 1) ends at the probe point: its far cap centre.
  const auto& rod = s.bodies[1].meshes.at(0);
  double far = -1e300;
  for (const auto& p : rod.positions) far = std::max(far, static_cast<double>(p.y()));
  EXPECT_NEAR(far, s.probes[0].local.translation().y(), 1e-4);  // float mesh
}

TEST(KinematicsPendulum, V2ProbeIsTheRodTip) {
  const bv::Scene s = bv::load_scene(bt::paper_script("impact_pendulum_v2.scn"));
  expect_tip_follows_rod(s);
}

TEST(KinematicsPendulum, BodyFramesTurnAboutTheJointAxis) {
  bv::BuildOptions o;
  o.env_parts = "";
  const bv::Scene s = bv::load_scene(bt::paper_script("impact_pendulum_v1.scn"), o);
  const auto frames = bv::body_frames(s, bv::pose_from_script_units(s, {30}));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0].isApprox(Eigen::Isometry3d::Identity()));
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(frames[1].linear().isApprox(expected, 1e-15));
  EXPECT_LT(frames[1].translation().norm(), 1e-15);
}
