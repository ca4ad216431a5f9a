// Building the Scene from the syntax tree: what Set, Render and Probe mean for
// composites and bodies, geometry placement, colour clamping, and the semantic errors
// (unknown names, a body beyond the joints, misused names) with their locations.

#include <gtest/gtest.h>

#include "tests/visual/script_files.h"
#include "visual/script/build_scene.h"
#include "visual/script/load_script.h"
#include "visual/script/parser.h"

namespace bv = bondsim::visual;
namespace bt = bondsim::testing;
using Eigen::Vector3d;

namespace {

bv::Scene build(const std::string& text) {
  bv::BuildOptions options;
  options.env_parts = "";
  return bv::build_scene(bv::parse_script_text(text, "t.scn"), options);
}

std::string error_of(const std::string& text) {
  try {
    build(text);
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Box {
  Vector3d lo = Vector3d::Constant(1e300), hi = Vector3d::Constant(-1e300);
};
Box bounds(const bv::Mesh& m) {
  Box b;
  for (const auto& p : m.positions) {
    b.lo = b.lo.cwiseMin(p.cast<double>());
    b.hi = b.hi.cwiseMax(p.cast<double>());
  }
  return b;
}

// Mesh positions are single precision: 1e-4 mm at 1000 mm is a few float ulps.
constexpr double kFloatTol = 1e-4;

void expect_box(const bv::Mesh& m, const Vector3d& lo, const Vector3d& hi) {
  const Box b = bounds(m);
  EXPECT_TRUE((b.lo - lo).cwiseAbs().maxCoeff() < kFloatTol) << b.lo.transpose() << " vs " << lo.transpose();
  EXPECT_TRUE((b.hi - hi).cwiseAbs().maxCoeff() < kFloatTol) << b.hi.transpose() << " vs " << hi.transpose();
}

}  // namespace

TEST(BuildScene, Table1BodiesAndTheirGeometry) {
  bv::BuildOptions options;
  options.env_parts = "";
  const bv::Scene s = bv::load_scene(bt::paper_script("impact_pendulum_v1.scn"), options);
  EXPECT_EQ(s.system_name, "Impact_Pendulum");
  ASSERT_EQ(s.joints.size(), 1u);
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[0].name, "Impact_Pendulum");
  EXPECT_EQ(s.bodies[1].name, "Impact_Pendulum#1");
  // "Set Impact_Pendulum add Base Ground": the four Base shapes and the Ground cube.
  ASSERT_EQ(s.bodies[0].meshes.size(), 5u);
  expect_box(s.bodies[0].meshes[0], {-28, -10, 10.84}, {12, 10, 15});     // upper plate
  expect_box(s.bodies[0].meshes[1], {-28, -10, -15}, {12, 10, -10.84});   // lower plate
  expect_box(s.bodies[0].meshes[2], {-28, -10, -10.84}, {-23, 10, 10.84});
  // The post: 5 mm cylinder turned by euler 0 -90 0 from +z to -x, from x = -28 up to -48.
  expect_box(s.bodies[0].meshes[3], {-48, -2.5, -2.5}, {-28, 2.5, 2.5});
  expect_box(s.bodies[0].meshes[4], {173.648, -500, 0}, {223.648, 1000, 500});  // Ground
  // Body 1, the pendulum: the rod along +y to the probe, the hub between the plates,
  // the pin through them.
  ASSERT_EQ(s.bodies[1].meshes.size(), 3u);
  expect_box(s.bodies[1].meshes[0], {-10.84, 0, -10.84}, {10.84, 1000, 10.84});
  expect_box(s.bodies[1].meshes[1], {-12, -12, -10.84}, {12, 12, 10.84});
  expect_box(s.bodies[1].meshes[2], {-3, -3, -19}, {3, 3, 19});
  EXPECT_TRUE(s.bodies[0].rendered);
  EXPECT_EQ(s.bodies[0].color, Eigen::Vector3f(0.91f, 0.0f, 0.0f));
  EXPECT_EQ(s.bodies[1].color, Eigen::Vector3f(0.0f, 0.6f, 0.6f));
  ASSERT_EQ(s.probes.size(), 1u);
  EXPECT_EQ(s.probes[0].name, "Point1");
  EXPECT_EQ(s.probes[0].body, 1);
  EXPECT_EQ(s.probes[0].refer, 0);
  EXPECT_EQ(s.probes[0].local.translation(), Vector3d(0, 1000, 0));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_TRUE(s.parts.empty());
}

TEST(BuildScene, JointsInSceneUnits) {
  const bv::Scene s = build(
      "Robot R Joint 1 (shift x 150 z 486.5) revolute y Joint 2 prismatic x\n"
      " initial (90 25) maximum (136 400);");
  ASSERT_EQ(s.joints.size(), 2u);
  EXPECT_EQ(s.joints[0].axis, Vector3d::UnitY());
  EXPECT_EQ(s.joints[0].offset.translation(), Vector3d(150, 0, 486.5));
  EXPECT_DOUBLE_EQ(s.joints[0].initial, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.joints[0].limit, 136 * std::numbers::pi / 180);
  EXPECT_EQ(s.joints[1].type, bv::JointType::Prismatic);
  EXPECT_EQ(s.joints[1].initial, 25.0);  // mm stay mm
  EXPECT_EQ(s.joints[1].limit, 400.0);
  EXPECT_EQ(s.bodies.size(), 3u);
  EXPECT_EQ(s.bodies[2].name, "R#2");
}

TEST(BuildScene, ColourIsClampedToZeroOne) {
  const bv::Scene s = build(
      "Robot R Joint 1 revolute z; cube A 1 1 1; Set R#1 add A;\n"
      "Render R#1 color 1.1 -0.5 0.25; Render R;");
  EXPECT_EQ(s.bodies[1].color, Eigen::Vector3f(1.0f, 0.0f, 0.25f));
  EXPECT_TRUE(s.bodies[0].rendered);  // Render without color keeps the default
  EXPECT_EQ(s.bodies[0].color, Eigen::Vector3f(0.8f, 0.8f, 0.8f));
}

TEST(BuildScene, NestedSetsComposeTransformsOuterTimesInner) {
  // Inner: the cube shifted by x 10. Outer: the set turned 90 deg about z, then shifted
  // y 5: a point p of the cube lands at shift(y5) * Rz(90) * shift(x10) * p.
  const bv::Scene s = build(
      "Project P; cube C 1 2 3;\n"
      "Set Inner add C (shift x 10);\n"
      "Set P add Inner (shift y 5 euler 90 0 0);\n"
      "Render P;");
  ASSERT_EQ(s.bodies[0].meshes.size(), 1u);
  // Cube [0,1]x[0,2]x[0,3] -> x in [10,11] -> Rz90: (x,y) -> (-y, x) -> y + 5.
  expect_box(s.bodies[0].meshes[0], {-2, 15, 0}, {0, 16, 3});
}

TEST(BuildScene, SetCopiesTheGeometryItHasAtThatPoint) {
  const bv::Scene s = build(
      "Robot R Joint 1 revolute z; cube A 1 1 1; cube B 2 2 2;\n"
      "Set S add A;\n"
      "Set R add S;\n"        // body 0 takes S as it is now: A only
      "Set S add B (shift x 5);\n"  // S grows afterwards
      "Set R#1 add S;\n"      // body 1 takes both
      "Render R; Render R#1;");
  EXPECT_EQ(s.bodies[0].meshes.size(), 1u);
  ASSERT_EQ(s.bodies[1].meshes.size(), 2u);
  expect_box(s.bodies[1].meshes[1], {5, 0, 0}, {7, 2, 2});
}

TEST(BuildScene, SameItemInTwoBodiesAndTwiceInOneSet) {
  const bv::Scene s = build(
      "Robot R Joint 1 revolute z; cube A 1 1 1;\n"
      "Set R add A A (shift z 4); Set R#1 add A; Render R; Render R#1;");
  ASSERT_EQ(s.bodies[0].meshes.size(), 2u);
  expect_box(s.bodies[0].meshes[1], {0, 0, 4}, {1, 1, 5});
  EXPECT_EQ(s.bodies[1].meshes.size(), 1u);
}

TEST(BuildScene, ProbeDefaultsToTheModelFrameAndMayReferAnyBody) {
  const bv::Scene s = build(
      "Robot R Joint 1 revolute z Joint 2 revolute x;\n"
      "Probe A R#2 (shift x 3);  Probe B R refer R#1; Probe C R#1 refer R#2; Probe D R#0 refer R;");
  ASSERT_EQ(s.probes.size(), 4u);
  EXPECT_EQ(s.probes[3].body, 0);  // SYSTEM#0 is SYSTEM
  EXPECT_EQ(s.probes[0].body, 2);
  EXPECT_EQ(s.probes[0].refer, 0);
  EXPECT_EQ(s.probes[1].body, 0);
  EXPECT_EQ(s.probes[1].refer, 1);
  EXPECT_EQ(s.probes[2].refer, 2);
  EXPECT_EQ(s.probes[0].local.translation(), Vector3d(3, 0, 0));
}

TEST(BuildScene, WarningsForUnrenderedBodiesAndUnusedItems) {
  const bv::Scene s = build(
      "Robot R Joint 1 revolute z; cube A 1 1 1; cube Spare 1 1 1;\n"
      "Set R#1 add A;\nRender R;");
  ASSERT_EQ(s.warnings.size(), 3u);
  EXPECT_EQ(s.warnings[0], "t.scn:3:8: warning: body 'R' is rendered but has no geometry (no Set adds to it)");
  EXPECT_EQ(s.warnings[1], "t.scn:2:5: warning: body 'R#1' has geometry but no Render statement: it is not drawn");
  EXPECT_EQ(s.warnings[2], "t.scn:1:48: warning: cube 'Spare' is never added to a set or body");
}

TEST(BuildSceneErrors, BodyIndexBeyondTheJoints) {
  EXPECT_EQ(error_of("Project Impact_Pendulum Joint 1 revolute Z;\ncube A 1 1 1;\n"
                     "Set Impact_Pendulum#2 add A;"),
            "t.scn:3:5: error: body 'Impact_Pendulum#2' beyond the joints, expected "
            "Impact_Pendulum or Impact_Pendulum#1 (the system has 1 joint)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z;\nRender R#3 color 1 1 1;"),
            "t.scn:2:8: error: body 'R#3' beyond the joints, expected R or R#1 .. R#2 (the system "
            "has 2 joints)");
  EXPECT_EQ(error_of("Robot R;\nProbe Q R#1;"),
            "t.scn:2:9: error: body 'R#1' beyond the joints, expected R (the system has no joints)");
}

TEST(BuildSceneErrors, UnknownNameInSet) {
  const std::string e = error_of("Project P;\ncube Base 1 1 1;\nSet P add Bsae (shift x 1);");
  EXPECT_EQ(e, "t.scn:3:11: error: unknown name 'Bsae', expected a shape, part or set declared above\n"
               "  note: did you mean 'Base'?");
  EXPECT_EQ(error_of("Project P;\nSet P add Later; cube Later 1 1 1;"),
            "t.scn:2:11: error: unknown name 'Later', expected a shape, part or set declared above");
  EXPECT_EQ(error_of("Project P;\ncube A 1 1 1;\nSet B add a;"),
            "t.scn:3:11: error: unknown name 'a', expected a shape, part or set declared above\n"
            "  note: did you mean 'A'?");
}

TEST(BuildSceneErrors, UnknownNameInRenderAndProbe) {
  EXPECT_EQ(error_of("Project Impact_Pendulum Joint 1 revolute z;\nRender Impact_Pendulm#1 color 1 1 1;"),
            "t.scn:2:8: error: unknown body 'Impact_Pendulm#1', expected a body: Impact_Pendulum "
            "or Impact_Pendulum#1 (the system has 1 joint)\n  note: did you mean 'Impact_Pendulum'?");
  EXPECT_EQ(error_of("Project P;\ncube C 1 1 1; Set Base add C;\nRender Base color 1 0 0;"),
            "t.scn:3:8: error: 'Base', a set, expected a body: P (the system has no joints)");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z;\nProbe Q P#1 refer Nowhere;"),
            "t.scn:2:19: error: unknown body 'Nowhere', expected a body: P or P#1 (the system "
            "has 1 joint)");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z;\nProbe Q Tip (shift x 1);"),
            "t.scn:2:9: error: unknown body 'Tip', expected a body: P or P#1 (the system has 1 "
            "joint)");
}

TEST(BuildSceneErrors, MisusedNames) {
  EXPECT_EQ(error_of("Project P Joint 1 revolute z;\nSet S add P#1;"),
            "t.scn:2:11: error: 'P#1', a body, expected a shape, part or set to add");
  EXPECT_EQ(error_of("Project P;\ncube A 1 1 1;\ncylinder A diameter 1 length 1;"),
            "t.scn:3:10: error: second declaration of 'A' (a cube at 2:6), expected a new name");
  EXPECT_EQ(error_of("Project P;\ncube A 1 1 1;\ncube B 1 1 1;\nSet A add B;"),
            "t.scn:4:5: error: 'A', a cube (at 2:6), expected a set name (new, or a set to add to)");
  EXPECT_EQ(error_of("Project P;\ncube P 1 1 1;"),
            "t.scn:2:6: error: 'P', the system's name, expected a name of its own for the cube");
  EXPECT_EQ(error_of("Project P;\ncube A 1 1 1;\nSet Q#1 add A;"),
            "t.scn:3:5: error: unknown body 'Q#1', expected a body: P (the system has no joints)");
  EXPECT_EQ(error_of("Project P;\nProbe T P; Probe T P;"),
            "t.scn:2:18: error: second probe 'T', expected a new probe name");
}

TEST(BuildSceneErrors, InvalidShapeGeometry) {
  EXPECT_EQ(error_of("Project P;\nprism Bow length 1 polygon (0 0 2 2 2 0 0 2);"),
            "t.scn:2:7: error: edges 1-2 and 3-4 cross in prism 'Bow', expected a simple polygon "
            "(edges meeting only at shared corners)");
  EXPECT_EQ(error_of("Project P;\nmodule M vertices (0 0 0 1 0 0 2 0 0) faces ((0 1 2));"),
            "t.scn:2:8: error: face 1 has no area in module 'M', expected faces with area");
}

TEST(BuildSceneErrors, DamagedTable1FailsWithALocatedError) {
  // Each one-character deletion of Table 1 either builds or is a SourceError with a
  // location inside the text: the semantic checks never crash or throw anything else.
  const std::string text = bt::read_text(bt::paper_script("impact_pendulum_v1.scn"));
  int errors = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    try {
      build(text.substr(0, i) + text.substr(i + 1));
    } catch (const bondsim::SourceError& e) {
      ++errors;
      EXPECT_GE(e.where().line, 1) << i;
      EXPECT_GE(e.where().column, 1) << i;
    }
  }
  EXPECT_GT(errors, 0);
}
