// The visualizer's handshake and answers for a scene with mimic joints
// (visual/serve/scene_service.h): the offer names one unit per independent joint, and a
// STATE of those values gives the probes where the mimic joints follow their leaders
// (the frames computed by hand: a gripper whose second finger mirrors the first).

#include <gtest/gtest.h>

#include <cmath>

#include "visual/script/build_scene.h"
#include "visual/script/parser.h"
#include "visual/serve/scene_service.h"

namespace bv = bondsim::visual;
namespace ipc = bondsim::ipc;

TEST(CosimSceneServiceMimic, OfferAndAnswerCountTheIndependentJoints) {
  bv::BuildOptions options;
  options.env_parts = "";
  const bv::Scene scene = bv::build_scene(
      bv::parse_script_text("Robot Grip\n  Joint 1 (shift z 100) revolute z\n  Joint 2 (shift y 20) prismatic y\n"
                            "  Joint 3 (shift y -20) prismatic y on 1 follows 2 times -1 plus 3\n"
                            "  Joint 4 (shift x 50) revolute z on 0 follows 1 times 0.5\n;\n"
                            "Probe F3 Grip#3; Probe T Grip#4 (shift x 10);\n",
                            "grip.scn"),
      options);
  bv::SceneService service(scene, {});
  EXPECT_EQ(service.offer("").joint_units, (std::vector<std::string>{"rad", "mm"}));
  const double q1 = 0.8, q2 = 6.0;
  const ipc::ProbeReply r = service.answer(ipc::State{1, 0.0, {q1, q2}});
  ASSERT_EQ(r.points.size(), 2u);
  // F3 at Rz(q1) (0, -20 - q2 + 3, 100); T at (50, 0, 0) + Rz(q1 / 2) (10, 0, 0).
  const double y3 = -20 - q2 + 3;
  EXPECT_NEAR(r.points[0].x, -std::sin(q1) * y3, 1e-12);
  EXPECT_NEAR(r.points[0].y, std::cos(q1) * y3, 1e-12);
  EXPECT_NEAR(r.points[0].z, 100, 1e-12);
  EXPECT_NEAR(r.points[1].x, 50 + 10 * std::cos(q1 / 2), 1e-12);
  EXPECT_NEAR(r.points[1].y, 10 * std::sin(q1 / 2), 1e-12);
}
