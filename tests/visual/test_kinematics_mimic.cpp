// Mimic joints (`follows j times A plus B`): the pose holds only the independent joints,
// every mimic joint takes q_k = A q_j + B (script units), and the frames of a tree with
// mimic joints of every kind (same type, opposite sign, an offset, a prismatic joint
// following a revolute one) against frames composed by hand in this file from
// written-out rotation matrices at random poses.  Also the pose-size rules: initial,
// maximum, --pose and the limits count only the independent joints.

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
  return bv::build_scene(bv::parse_script_text(text, "mimic.scn"), options);
}

std::string error_of(const std::string& text) {
  try {
    build(text);
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}


// A gripper: joint 3 mirrors joint 2, joint 5 follows joint 4 at half rate from 10 deg,
// joint 6 (on the base) turns at twice joint 1's rate, joint 7 slides 3 mm per degree
// of joint 1.  Independent: joints 1, 2 and 4.
const char* const kGripper = R"(
Robot G
  Joint 1 (shift z 50) revolute z
  Joint 2 (shift x 30) prismatic y
  Joint 3 (shift x -30) prismatic y on 1 follows 2 times -1
  Joint 4 (shift z 20) revolute x on 2
  Joint 5 (shift y 10) revolute x on 4 follows 4 times 0.5 plus 10
  Joint 6 revolute z on 0 follows 1 times 2 plus -30
  Joint 7 (shift x 5) prismatic x on 1 follows 1 times 3 plus 2
  initial (10 5 20)
  maximum (90 40 45)
;
Probe F3 G#3 (shift y -4);
Probe F5 G#5 (shift z 6) refer G#3;
)";

// q1 (rad), q2 (mm), q4 (rad): the independent joints.
std::vector<Matrix4d> hand_frames(double q1, double q2, double q4) {
  std::vector<Matrix4d> m(8);
  m[0] = Matrix4d::Identity();
  m[1] = translation(0, 0, 50) * rot_z(q1);
  m[2] = m[1] * translation(30, 0, 0) * translation(0, q2, 0);
  m[3] = m[1] * translation(-30, 0, 0) * translation(0, -q2, 0);
  m[4] = m[2] * translation(0, 0, 20) * rot_x(q4);
  m[5] = m[4] * translation(0, 10, 0) * rot_x(0.5 * q4 + 10 * kDeg);
  m[6] = rot_z(2 * q1 - 30 * kDeg);
  m[7] = m[1] * translation(5, 0, 0) * translation(3 * (q1 / kDeg) + 2, 0, 0);
  return m;
}

}  // namespace

TEST(KinematicsMimic, PoseHoldsTheIndependentJoints) {
  const bv::Scene s = build(kGripper);
  ASSERT_EQ(s.joints.size(), 7u);
  EXPECT_EQ(bv::pose_size(s), 3u);
  EXPECT_EQ(bv::pose_joints(s), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(bv::pose_joint_types(s),
            (std::vector<bv::JointType>{bv::JointType::Revolute, bv::JointType::Prismatic, bv::JointType::Revolute}));
  // initial and maximum hold one value per independent joint, in order.
  const bv::Pose q0 = bv::initial_pose(s);
  ASSERT_EQ(q0.size(), 3);
  EXPECT_DOUBLE_EQ(q0[0], 10 * kDeg);
  EXPECT_EQ(q0[1], 5.0);
  EXPECT_DOUBLE_EQ(q0[2], 20 * kDeg);
  EXPECT_DOUBLE_EQ(s.joints[3].limit, 45 * kDeg);
  EXPECT_EQ(s.joints[2].limit, 0.0);  // a mimic joint has no limit of its own
  EXPECT_EQ(s.joints[2].follows, 2);
  EXPECT_EQ(s.joints[2].times, -1.0);
  EXPECT_DOUBLE_EQ(s.joints[4].plus, 10 * kDeg);
  EXPECT_DOUBLE_EQ(s.joints[6].times, 3 / kDeg);  // mm per rad
  // The mimic joints' initial values follow their leaders'.
  EXPECT_DOUBLE_EQ(s.joints[2].initial, -5.0);
  EXPECT_DOUBLE_EQ(s.joints[5].initial, -10 * kDeg);
  EXPECT_DOUBLE_EQ(s.joints[6].initial, 32.0);
  // --pose values: degrees and mm of the independent joints.
  const bv::Pose q = bv::pose_from_script_units(s, {30, -7, 90});
  EXPECT_DOUBLE_EQ(q[0], 30 * kDeg);
  EXPECT_EQ(q[1], -7.0);
  EXPECT_DOUBLE_EQ(q[2], 90 * kDeg);
  try {
    bv::pose_from_script_units(s, {1, 2, 3, 4, 5, 6, 7});
    ADD_FAILURE() << "seven values for three independent joints";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "7 joint values, expected 3 (one per independent joint of G; joint 3 follows joint 2)");
  }
  EXPECT_THROW(bv::body_frames(s, Eigen::VectorXd::Zero(7)), std::invalid_argument);
  // Limits: joint 4 (the third value) beyond +-45 deg; its mimic joint 5 is not checked.
  const auto v = bv::limit_violations(s, bv::pose_from_script_units(s, {0, 0, 50}));
  EXPECT_EQ(v, std::vector<std::string>{"joint 4 at 50 deg is beyond its limit of +-45 deg"});
}

TEST(KinematicsMimic, FramesAndProbesMatchHandComposition) {
  const bv::Scene s = build(kGripper);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> travel(-40.0, 40.0);
  // As in test_kinematics_tree.cpp: a few 4x4 products with entries up to ~600 mm
  // (joint 7 slides up to 3 mm/deg * 180 deg) round at ~1e-13 mm; 1e-9 mm catches any
  // wrong factor, offset or leader.
  constexpr double tol = 1e-9;
  for (int trial = 0; trial < 200; ++trial) {
    const double q1 = angle(rng), q2 = travel(rng), q4 = angle(rng);
    const auto frames = bv::body_frames(s, Eigen::Vector3d(q1, q2, q4));
    const auto want = hand_frames(q1, q2, q4);
    ASSERT_EQ(frames.size(), want.size());
    for (std::size_t b = 0; b < want.size(); ++b)
      EXPECT_LT((frames[b].matrix() - want[b]).cwiseAbs().maxCoeff(), tol) << "body " << b << " trial " << trial;
    const Eigen::VectorXd all = bv::joint_values(s, Eigen::Vector3d(q1, q2, q4));
    ASSERT_EQ(all.size(), 7);
    EXPECT_DOUBLE_EQ(all[2], -q2);
    EXPECT_DOUBLE_EQ(all[6], 3 * q1 / kDeg + 2);
    const auto probes = bv::probe_coordinates(s, Eigen::Vector3d(q1, q2, q4));
    const Vector3d f3 = (want[3] * Eigen::Vector4d(0, -4, 0, 1)).head<3>();
    const Vector3d f5 = (want[3].inverse() * want[5] * Eigen::Vector4d(0, 0, 6, 1)).head<3>();
    EXPECT_LT((probes[0] - f3).norm(), tol);
    EXPECT_LT((probes[1] - f5).norm(), tol);
  }
}

TEST(KinematicsMimic, HandBuiltSceneWithAMimicLeaderIsRefused) {
  bv::Scene s;
  s.system_name = "S";
  s.joints.resize(3);
  for (int k = 0; k < 3; ++k) {
    s.joints[static_cast<std::size_t>(k)].index = k + 1;
    s.joints[static_cast<std::size_t>(k)].parent = k;
  }
  s.joints[1].follows = 1;
  s.joints[2].follows = 2;  // follows a mimic joint
  s.bodies.resize(4);
  EXPECT_THROW(bv::body_frames(s, Eigen::VectorXd::Zero(1)), std::invalid_argument);
  s.joints[2].follows = 3;  // follows itself
  EXPECT_THROW(bv::body_frames(s, Eigen::VectorXd::Zero(1)), std::invalid_argument);
}

TEST(KinematicsMimic, Errors) {
  // j must be an earlier joint, not a mimic joint itself.
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 2;"),
            "mimic.scn:1:55: error: joint 2 after 'follows', expected joint 1 (the independent joint that "
            "joint 2 follows)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z follows 1;"),
            "mimic.scn:1:36: error: joint 1 after 'follows', expected an earlier joint (joint 1 is the "
            "first) (the independent joint that joint 1 follows)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z Joint 3 prismatic x follows 0;"),
            "mimic.scn:1:75: error: '0' after 'follows', expected a joint from 1 to 2 (the independent "
            "joint that joint 3 follows)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1\n"
                     "  Joint 3 revolute x on 1 follows 2 times 2;"),
            "mimic.scn:2:35: error: joint 2 after 'follows', itself following joint 1, expected an "
            "independent joint (joint 3 may follow joint 1 directly)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows R;"),
            "mimic.scn:1:55: error: 'R', expected joint 1 after 'follows' (the independent joint that "
            "joint 2 follows)");
  // A and B are numbers, finite (the lexer refuses 1e999); A in mm per rad must stay finite.
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 times plus 2;"),
            "mimic.scn:1:63: error: 'plus', expected a number A after 'times' (joint 2 = A * joint 1 + B)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 prismatic z follows 1 plus x;"),
            "mimic.scn:1:63: error: 'x', expected a number B (mm) after 'plus' (joint 2 = A * joint 1 + B)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 times 1e999;"),
            "mimic.scn:1:63: error: bad number '1e999', expected a decimal number");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 prismatic z follows 1 times 1e308;"),
            "mimic.scn:1:64: error: factor 1e+308 after 'times', expected a factor whose value in mm per rad "
            "is finite");
  // What may follow: the order is on, follows, times, plus.
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 plus 1 times 2;"),
            "mimic.scn:1:64: error: 'times', expected Joint, initial, maximum or ';' in the Robot statement "
            "begun at 1:1");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 on 0;"),
            "mimic.scn:1:57: error: 'on', expected 'times', 'plus', Joint, initial, maximum or ';' in the "
            "Robot statement begun at 1:1");
  // The lists count the independent joints.
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 initial (1 2);"),
            "mimic.scn:1:57: error: 2 initial values, expected 1 (one per independent joint; joint 2 follows "
            "joint 1)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z follows 1 maximum (1 2);"),
            "mimic.scn:1:57: error: 2 maximum values, expected 1 (one per independent joint; joint 2 follows "
            "joint 1)");
}
