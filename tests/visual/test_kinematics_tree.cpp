// Forward kinematics of a joint tree (`on m`): every body frame and probe of a script
// whose joints branch, against frames composed by hand in this file from explicit
// rotation matrices along each body's path to the base (no joint_motion, no Eigen
// AngleAxis), at random poses; and a chain written with `on k-1` everywhere is the
// chain written without it, bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "visual/scene/kinematics.h"
#include "visual/script/build_scene.h"
#include "visual/script/parser.h"
#include "tests/visual/hand_transforms.h"

namespace bv = bondsim::visual;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using namespace bondsim::testing;

namespace {

bv::Scene build(const std::string& text) {
  bv::BuildOptions options;
  options.env_parts = "";
  return bv::build_scene(bv::parse_script_text(text, "tree.scn"), options);
}


// Joints 2 and 3 both hang on body 1, joint 4 on 3, joint 5 on the base, joint 6 on 2.
const char* const kTree = R"(
Robot T (euler -90 -90 90)
  Joint 1 (shift z 100) revolute z
  Joint 2 (shift x 50 euler 0 90 0) revolute y
  Joint 3 (shift y 30 z 10) prismatic x on 1
  Joint 4 (euler 30 0 0 shift x 20) revolute z on 3
  Joint 5 (shift x -40) revolute x on 0
  Joint 6 (shift z 5) prismatic z on 2
;
Probe P4 T#4 (shift x 7 y 1 z 2);
Probe P6 T#6 (shift y 3) refer T#3;
Probe P5 T#5 (shift z 11) refer T#4;
)";

// The same frames, composed along each body's path.  q in rad / mm.
std::vector<Matrix4d> hand_frames(const Eigen::VectorXd& q) {
  std::vector<Matrix4d> m(7);
  m[0] = Matrix4d::Identity();
  m[1] = translation(0, 0, 100) * rot_z(q[0]);
  m[2] = m[1] * translation(50, 0, 0) * euler(0, 90, 0) * rot_y(q[1]);
  m[3] = m[1] * translation(0, 30, 10) * translation(q[2], 0, 0);
  m[4] = m[3] * euler(30, 0, 0) * translation(20, 0, 0) * rot_z(q[3]);
  m[5] = translation(-40, 0, 0) * rot_x(q[4]);
  m[6] = m[2] * translation(0, 0, 5) * translation(0, 0, q[5]);
  return m;
}

Vector3d point(const Matrix4d& m, const Vector3d& p) { return (m * p.homogeneous()).head<3>(); }

}  // namespace

TEST(KinematicsTree, ParentsComeFromOn) {
  const bv::Scene s = build(kTree);
  ASSERT_EQ(s.joints.size(), 6u);
  const int parents[] = {0, 1, 1, 3, 0, 2};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(s.joints[k].parent, parents[k]) << "joint " << k + 1;
  ASSERT_EQ(s.bodies.size(), 7u);
}

TEST(KinematicsTree, BodyFramesAndProbesMatchHandComposition) {
  const bv::Scene s = build(kTree);
  const Matrix4d system = euler(-90, -90, 90);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> travel(-80.0, 80.0);
  // Frames of at most seven 4x4 products with entries up to ~250 mm: the two
  // compositions differ by rounding, ~1e-13 mm; 1e-9 mm (the IRB 1600 tests' bound)
  // leaves that margin and still catches any wrong parent (a shift of >= 5 mm).
  constexpr double tol = 1e-9;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(6);
    q << angle(rng), angle(rng), travel(rng), angle(rng), angle(rng), travel(rng);
    const std::vector<Matrix4d> want = hand_frames(q);
    const auto frames = bv::body_frames(s, q);
    const auto viewer = bv::viewer_body_poses(s, q);
    ASSERT_EQ(frames.size(), want.size());
    for (std::size_t b = 0; b < want.size(); ++b) {
      EXPECT_LT((frames[b].matrix() - want[b]).cwiseAbs().maxCoeff(), tol) << "body " << b << " trial " << trial;
      EXPECT_LT((viewer[b].matrix() - system * want[b]).cwiseAbs().maxCoeff(), tol) << "body " << b;
    }
    const auto probes = bv::probe_coordinates(s, q);
    ASSERT_EQ(probes.size(), 3u);
    const Vector3d p4 = point(want[4], Vector3d(7, 1, 2));
    const Vector3d p6 = point(want[3].inverse() * want[6], Vector3d(0, 3, 0));
    const Vector3d p5 = point(want[4].inverse() * want[5], Vector3d(0, 0, 11));
    EXPECT_LT((probes[0] - p4).norm(), tol) << trial;
    EXPECT_LT((probes[1] - p6).norm(), tol) << trial;
    EXPECT_LT((probes[2] - p5).norm(), tol) << trial;
  }
}

TEST(KinematicsTree, TwoFingersOnOneHand) {
  // The docs' example (docs/scene-language.md, Kinematics): body 3 follows joint 1, not 2.
  const bv::Scene s = build(
      "Robot Hand\n  Joint 1 (shift z 100) revolute z\n  Joint 2 (shift y 20) prismatic y\n"
      "  Joint 3 (shift y -20) prismatic y on 1\n;");
  const double q1 = 0.7, q2 = 4.0, q3 = -6.0;
  const auto frames = bv::body_frames(s, Eigen::Vector3d(q1, q2, q3));
  const Vector3d finger2(-std::sin(q1) * (20 + q2), std::cos(q1) * (20 + q2), 100);
  const Vector3d finger3(-std::sin(q1) * (-20 + q3), std::cos(q1) * (-20 + q3), 100);
  EXPECT_LT((frames[2].translation() - finger2).norm(), 1e-12);
  EXPECT_LT((frames[3].translation() - finger3).norm(), 1e-12);
}

TEST(KinematicsTree, ExplicitChainIsTheChain) {
  auto with = [](const std::string& a, const std::string& b, const std::string& c) {
    return build("Robot R\n"
                 "  Joint 1 (shift z 486.5) revolute z\n"
                 "  Joint 2 (shift x 150) revolute y" + a + "\n"
                 "  Joint 3 (shift z 475 euler 10 20 30) revolute y" + b + "\n"
                 "  Joint 4 (shift x 600) prismatic x" + c + "\n;");
  };
  const bv::Scene chain = with("", "", "");
  const bv::Scene explicit_chain = with(" on 1", " on 2", " on 3");
  const Eigen::Vector4d q(0.3, -1.1, 2.2, 35.0);
  const auto a = bv::body_frames(chain, q), b = bv::body_frames(explicit_chain, q);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].matrix(), b[k].matrix()) << k;
}

TEST(KinematicsTree, HandBuiltSceneWithALaterParentIsRefused) {
  bv::Scene s;
  s.system_name = "S";
  s.joints.resize(2);
  s.joints[0].index = 1;
  s.joints[1].index = 2;
  s.joints[1].parent = 2;
  s.bodies.resize(3);
  EXPECT_THROW(bv::body_frames(s, Eigen::Vector2d(0, 0)), std::invalid_argument);
}
