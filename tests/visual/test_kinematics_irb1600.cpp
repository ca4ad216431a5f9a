// Kinematics of the paper's Table 4 script against the paper's own DH solution (Eq. 1-2,
// tests/support/irb1600_dh.h): the probe equals p of Eq. 2 with each script angle equal
// to the DH theta_i, along the Eq. 3 trajectory and at random poses, to 1e-9 mm; the
// joint axes agree in sign; the parts are drawn in world coordinates at the zero pose.

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "tests/support/irb1600_dh.h"
#include "tests/visual/script_files.h"
#include "geometry/meshfile/read_mesh.h"
#include "visual/scene/kinematics.h"
#include "visual/script/load_script.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Both sides are a product of six rigid transforms in double precision on lengths of
// ~1000 mm: rounding is ~1e-12 mm; the brief's 1e-9 mm leaves three orders of margin.
constexpr double kTolMm = 1e-9;

const bv::Scene& robot() {
  static const bv::Scene scene = bv::load_scene(bt::paper_script("abb_irb1600_12.scn"));
  return scene;
}

bv::Pose pose_of(const bt::Irb1600Angles& q) { return Eigen::Map<const Eigen::VectorXd>(q.data(), 6); }

}  // namespace

TEST(KinematicsIrb1600, ProbeEqualsDhAlongTheEq3Trajectory) {
  const bv::Scene& s = robot();
  ASSERT_EQ(s.probes.size(), 1u);
  double worst = 0.0;
  for (int k = 0; k <= 1000; ++k) {  // t = 0, 0.025, ..., 25 s
    const double t = 25.0 * k / 1000.0;
    const bt::Irb1600Angles q = bt::irb1600_eq3_angles(t);
    const Eigen::Vector3d probe = bv::probe_coordinates(s, pose_of(q)).at(0);
    const Eigen::Vector3d dh = bt::irb1600_tip(q);
    worst = std::max(worst, (probe - dh).cwiseAbs().maxCoeff());
    ASSERT_LT((probe - dh).cwiseAbs().maxCoeff(), kTolMm) << "t = " << t << "\nprobe " << probe.transpose()
                                                          << "\nDH    " << dh.transpose();
  }
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.3e", worst);
  RecordProperty("worst_abs_difference_mm", worst_text);
}

TEST(KinematicsIrb1600, ProbeEqualsDhAtRandomPoses) {
  const bv::Scene& s = robot();
  std::mt19937 rng(20150507);
  for (int trial = 0; trial < 500; ++trial) {
    bt::Irb1600Angles q{};
    for (std::size_t k = 0; k < 6; ++k) {
      std::uniform_real_distribution<double> u(-s.joints[k].limit, s.joints[k].limit);
      q[k] = u(rng);
    }
    const Eigen::Vector3d d = bv::probe_coordinates(s, pose_of(q)).at(0) - bt::irb1600_tip(q);
    ASSERT_LT(d.cwiseAbs().maxCoeff(), kTolMm) << "trial " << trial;
  }
}

TEST(KinematicsIrb1600, KnownPointsOfThePaper) {
  const bv::Scene& s = robot();
  const Eigen::Vector3d start = bv::probe_coordinates(s, bv::initial_pose(s)).at(0);
  EXPECT_LT((start - Eigen::Vector3d(815, 0, 961.5)).norm(), kTolMm);
  const bv::Pose end = bv::pose_from_script_units(s, {-180, -60, -40, -180, -115, -180});
  const Eigen::Vector3d p = bv::probe_coordinates(s, end).at(0);
  // The paper gives 3 decimals.
  EXPECT_NEAR(p.x(), 302.766, 5e-4);
  EXPECT_NEAR(p.y(), 0.0, kTolMm);
  EXPECT_NEAR(p.z(), 1298.061, 5e-4);
  // At the end of Eq. 3 every joint is within (at) its limit: no warning.
  EXPECT_TRUE(bv::limit_violations(s, pose_of(bt::irb1600_eq3_angles(25.0))).empty());
}

TEST(KinematicsIrb1600, JointAxesAreTheDhZAxesWithTheSameSign) {
  // DH joint i turns about z_(i-1) of A_1 ... A_(i-1); the script's joint i turns about
  // its axis in body i-1's frame.  Equal world axes (not opposite) is what makes script
  // angle = DH theta_i rather than -theta_i.
  const bv::Scene& s = robot();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    bt::Irb1600Angles q{};
    for (auto& v : q) v = u(rng);
    const auto frames = bv::body_frames(s, pose_of(q));
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int i = 1; i <= 6; ++i) {
      const auto& j = s.joints[static_cast<std::size_t>(i - 1)];
      const Eigen::Vector3d script_axis =
          (frames[static_cast<std::size_t>(i - 1)] * j.offset).linear() * j.axis;
      const Eigen::Vector3d dh_axis = T.block<3, 1>(0, 2);
      EXPECT_LT((script_axis - dh_axis).norm(), 1e-12) << "joint " << i;
      const Eigen::Vector3d script_origin = (frames[static_cast<std::size_t>(i - 1)] * j.offset).translation();
      // DH frame i-1 sits on joint i's axis (not necessarily at the script's origin).
      const Eigen::Vector3d off = script_origin - T.block<3, 1>(0, 3);
      EXPECT_LT((off - off.dot(dh_axis) * dh_axis).norm(), 1e-9) << "joint " << i;
      T = T * bt::irb1600_a_eq1(i, q[static_cast<std::size_t>(i - 1)]);
    }
  }
}

TEST(KinematicsIrb1600, BodyFramesDifferFromDhFramesByAConstantRotation) {
  // Body k of the script and DH frame k are both fixed in link k, so at every pose they
  // differ by the same rotation (DH frames are turned, e.g. theta_6 + pi): the whole
  // chain agrees, not only the flange position.
  const bv::Scene& s = robot();
  auto dh_frames = [](const bt::Irb1600Angles& q) {
    std::vector<Eigen::Matrix3d> R{Eigen::Matrix3d::Identity()};
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int i = 1; i <= 6; ++i) {
      T = T * bt::irb1600_a_eq1(i, q[static_cast<std::size_t>(i - 1)]);
      R.push_back(T.block<3, 3>(0, 0));
    }
    return R;
  };
  const auto dh0 = dh_frames({});
  const auto sc0 = bv::body_frames(s, bv::Pose::Zero(6));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    bt::Irb1600Angles q{};
    for (auto& v : q) v = u(rng);
    const auto dh = dh_frames(q);
    const auto sc = bv::body_frames(s, pose_of(q));
    for (std::size_t k = 1; k <= 6; ++k) {
      const Eigen::Matrix3d c0 = sc0[k].linear().transpose() * dh0[k];
      const Eigen::Matrix3d c = sc[k].linear().transpose() * dh[k];
      EXPECT_LT((c - c0).cwiseAbs().maxCoeff(), 1e-12) << "body " << k << " trial " << trial;
    }
  }
}

TEST(KinematicsIrb1600, PartsAreDrawnInWorldCoordinatesAtTheZeroPose) {
  // Each body's mesh placed by its frame at the zero pose must be the part file's own
  // coordinates: that is what Table 4's shifts (x -150 z -486.5 for body 2, ...) undo.
  const bv::Scene& s = robot();
  ASSERT_EQ(s.parts.size(), 7u);
  const auto frames = bv::body_frames(s, bv::Pose::Zero(6));
  for (std::size_t k = 0; k < 7; ++k) {
    const auto soup = bondsim::geometry::read_mesh(s.parts[k].path);
    Eigen::Vector3d flo = Eigen::Vector3d::Constant(1e300), fhi = -flo;
    for (const auto& p : soup.positions) {
      flo = flo.cwiseMin(p);
      fhi = fhi.cwiseMax(p);
    }
    ASSERT_EQ(s.bodies[k].meshes.size(), 1u);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& p : s.bodies[k].meshes[0].positions) {
      const Eigen::Vector3d w = frames[k] * p.cast<double>();
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    // Body meshes are single precision: 1e-3 mm covers float rounding at 2000 mm.
    EXPECT_LT((lo - flo).cwiseAbs().maxCoeff(), 1e-3) << s.parts[k].name;
    EXPECT_LT((hi - fhi).cwiseAbs().maxCoeff(), 1e-3) << s.parts[k].name;
  }
}

TEST(KinematicsIrb1600, LimitViolationsAreReported) {
  const bv::Scene& s = robot();
  const auto v = bv::limit_violations(s, bv::pose_from_script_units(s, {0, 140, 0, 0, -116, 0}));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], "joint 2 at 140 deg is beyond its limit of +-136 deg");
  EXPECT_EQ(v[1], "joint 5 at -116 deg is beyond its limit of +-115 deg");
  EXPECT_THROW(bv::probe_coordinates(s, bv::Pose::Zero(5)), std::invalid_argument);
}
