// The Contact statement: parsing, what its sides resolve to (a body's shapes, a set's
// shapes on the body it was added to), the collision shapes build_scene keeps beside
// the meshes, and every error, located, in one table.

#include <gtest/gtest.h>

#include <fstream>

#include "geometry/meshfile/write_stl.h"
#include "tests/geometry/test_meshes.h"
#include "tests/visual/script_files.h"
#include "tests/visual/temp_dir.h"
#include "visual/script/build_scene.h"
#include "visual/script/parser.h"

namespace bv = bondsim::visual;
namespace bg = bondsim::geometry;
namespace bt = bondsim::testing;
using Eigen::Vector3d;

namespace {

bv::Scene build(const std::string& text, const std::vector<std::string>& part_dirs = {}) {
  bv::BuildOptions options;
  options.env_parts = "";
  options.part_dirs.assign(part_dirs.begin(), part_dirs.end());
  return bv::build_scene(bv::parse_script_text(text, "t.scn"), options);
}

std::string error_of(const std::string& text, const std::vector<std::string>& part_dirs = {}) {
  try {
    build(text, part_dirs);
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kTwoBodies =
    "Project P Joint 1 revolute z Joint 2 revolute z;\n"
    "cube A 10 20 30;\n"
    "sphere S diameter 4;\n"
    "Set Floor add A (shift z -30);\n"
    "Set P add Floor;\n"
    "Set Arm add S;\n"
    "Set Hand add Arm (shift x 5);\n"
    "Set P#1 add Hand;\n";

}  // namespace

TEST(ContactStatement, SidesAreABodyOrASetOnOneBody) {
  const bv::Scene s = build(kTwoBodies + "Contact Grip P#1 Floor margin 2.5;\nContact Other Arm P;\n");
  ASSERT_EQ(s.contacts.size(), 2u);
  const auto& c = s.contacts[0];
  EXPECT_EQ(c.name, "Grip");
  EXPECT_EQ(c.body_a, 1);
  EXPECT_EQ(c.body_b, 0);
  EXPECT_DOUBLE_EQ(c.margin, 2.5);
  EXPECT_EQ(c.shapes_a, std::vector<std::size_t>{0});
  EXPECT_EQ(c.shapes_b, std::vector<std::size_t>{0});
  // A set nested in another set names its own shapes on the body the outer set went to.
  EXPECT_EQ(s.contacts[1].body_a, 1);
  EXPECT_EQ(s.contacts[1].body_b, 0);
  EXPECT_DOUBLE_EQ(s.contacts[1].margin, 0.0);
}

TEST(ContactStatement, ShapesAreExactAndPlacedByTheSets) {
  const bv::Scene s = build(kTwoBodies);
  ASSERT_EQ(s.bodies[0].collision.size(), 1u);
  const auto& floor = s.bodies[0].collision[0];
  const auto* box = std::get_if<bg::BoxShape>(&floor.geometry);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->size, Vector3d(10, 20, 30));
  // The cube's corner is at its origin (shift z -30): the centred box sits at (5, 10, -15).
  EXPECT_TRUE(floor.local.translation().isApprox(Vector3d(5, 10, -15)));
  EXPECT_EQ(floor.source, "cube 'A'");
  const auto& hand = s.bodies[1].collision.at(0);
  const auto* sphere = std::get_if<bg::SphereShape>(&hand.geometry);
  ASSERT_NE(sphere, nullptr);
  EXPECT_DOUBLE_EQ(sphere->radius, 2.0);
  EXPECT_TRUE(hand.local.translation().isApprox(Vector3d(5, 0, 0)));
}

TEST(ContactStatement, PrimitivesBecomeTheirExactShapes) {
  const bv::Scene s = build(
      "Project P;\ncylinder C diameter 8 length 30 resolution 12;\ncone K diameter 6 length 9;\n"
      "cone F diameter 6 top 2 length 9 resolution 10;\nprism Q length 4 polygon (0 0 3 0 3 3 0 3);\n"
      "prism L length 4 polygon (0 0 3 0 3 1 1 1 1 3 0 3);\nSet P add C K F Q L;\n");
  const auto& c = s.bodies[0].collision;
  ASSERT_EQ(c.size(), 5u);
  const auto* cyl = std::get_if<bg::CylinderShape>(&c[0].geometry);
  ASSERT_NE(cyl, nullptr);
  EXPECT_DOUBLE_EQ(cyl->radius, 4);
  EXPECT_DOUBLE_EQ(cyl->length, 30);
  EXPECT_TRUE(c[0].local.translation().isApprox(Vector3d(0, 0, 15)));  // z from 0 to 30
  ASSERT_NE(std::get_if<bg::ConeShape>(&c[1].geometry), nullptr);
  const auto* frustum = std::get_if<bg::ConvexShape>(&c[2].geometry);
  ASSERT_NE(frustum, nullptr);
  EXPECT_EQ(frustum->vertices.size(), 20u);  // two rings of the resolution
  ASSERT_NE(std::get_if<bg::ConvexShape>(&c[3].geometry), nullptr);  // a convex prism
  ASSERT_NE(std::get_if<bg::MeshShape>(&c[4].geometry), nullptr);    // an L: a mesh
}

TEST(ContactStatement, TheContactScriptIsTable1PlusOneStatement) {
  // scripts/impact_pendulum_v1_contact.scn is Table 1's V1 scene, unchanged, and the
  // Contact statement.
  const std::string v1 = bt::read_text(bt::paper_script("impact_pendulum_v1.scn"));
  const std::string contact = bt::read_text(bt::paper_script("impact_pendulum_v1_contact.scn"));
  auto statements = [](const std::string& text) {
    std::string out, line;
    std::istringstream in(text);
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '!') out += line + "\n";
    return out;
  };
  EXPECT_EQ(statements(contact), statements(v1) + "Contact Tip Impact_Pendulum#1 Ground;\n");
  const bv::Scene s = build(contact);
  ASSERT_EQ(s.contacts.size(), 1u);
  EXPECT_EQ(s.contacts[0].body_a, 1);
  EXPECT_EQ(s.contacts[0].shapes_a.size(), 3u);  // rod, hub, pin
  EXPECT_EQ(s.contacts[0].body_b, 0);
  EXPECT_EQ(s.contacts[0].shapes_b.size(), 1u);  // the ground block only, not the Base
}

TEST(ContactStatement, Errors) {
  const struct {
    std::string text;
    std::string error;
  } cases[] = {
      {"Contact X P P#1;",
       "t.scn:1:1: error: 'Contact', expected a Project or Robot statement before it (Contact names "
       "the bodies of the system)"},
      {"Contact;", "t.scn:9:8: error: ';', expected a contact name after 'Contact'"},
      {"Contact T P#1;",
       "t.scn:9:14: error: ';', expected a body SYSTEM or SYSTEM#k, or a set added to one (the "
       "contact's body B)"},
      {"Contact T P#1 Floor margin -1;",
       "t.scn:9:28: error: '-1', expected a number >= 0 (margin: the distance (mm) below which "
       "contact points are reported)"},
      {"Contact T P#1 Floor margin 1 2;",
       "t.scn:9:30: error: '2', expected ';' to end the Contact statement begun at 9:1"},
      {"Contact T P#1 Floor gap 1;",
       "t.scn:9:21: error: 'gap', expected 'margin' or ';' to end the Contact statement begun at 9:1"},
      {"Contact T P#1 Flor;",
       "t.scn:9:15: error: unknown name 'Flor' in contact 'T', expected a body P or P#1 .. P#2 "
       "(the system has 2 joints), or a set added to one\n  note: did you mean 'Floor'?"},
      {"Contact T P#3 Floor;",
       "t.scn:9:11: error: body 'P#3' beyond the joints, expected P or P#1 .. P#2 (the system has 2 "
       "joints)"},
      {"Contact T P#2 Floor;",
       "t.scn:9:11: error: body 'P#2' with no geometry (no Set adds to it) in contact 'T', expected "
       "a body with shapes or parts"},
      {"Contact T P#1 A;",
       "t.scn:9:15: error: 'A', a cube in contact 'T', expected a body P or P#1 .. P#2 (the system "
       "has 2 joints), or a set added to one"},
      {"Set Loose add S;\nContact T P#1 Loose;",
       "t.scn:10:15: error: set 'Loose' in contact 'T' is not added to a body, expected a set added "
       "to a body"},
      {"Set P#2 add Floor;\nContact T P#1 Floor;",
       "t.scn:10:15: error: set 'Floor' in contact 'T' is added to two bodies, 'P' and 'P#2', "
       "expected a set added to one body"},
      {"Contact T P#1 Hand;",
       "t.scn:9:15: error: 'Hand' on body 'P#1' like 'P#1' in contact 'T', expected two different "
       "bodies (one body's shapes never move apart)"},
      {"Contact T P#1 P;\nContact T P P#1;",
       "t.scn:10:9: error: second contact 'T' (the first is at 9:9), expected a new contact name"},
  };
  for (const auto& c : cases) {
    const std::string text = c.text.rfind("Contact X P P#1", 0) == 0 ? c.text : kTwoBodies + c.text;
    EXPECT_EQ(error_of(text), c.error) << c.text;
  }
}

TEST(ContactStatement, AnOpenPartIsAnErrorNamingIt) {
  bt::TempDir dir;
  bg::TriangleSoup open = bt::box_mesh(10, 10, 10);
  open.triangles.pop_back();  // one triangle missing: an open surface
  bg::write_binary_stl(dir.path() / "Lid.stl", open, "Lid");
  bg::write_binary_stl(dir.path() / "Block.stl", bt::box_mesh(10, 10, 10), "Block");
  const std::string head = "Project P Joint 1 revolute z;\nPart Lid;\nPart Block;\ncube G 9 9 9;\n"
                           "Set P add G;\n";
  // Drawn, an open part is fine; in a contact it is an error at the side naming it.
  EXPECT_EQ(error_of(head + "Set P#1 add Lid;\n", {dir.path().string()}), "(no error)");
  const std::string e = error_of(head + "Set P#1 add Lid;\nContact T P#1 P;\n", {dir.path().string()});
  EXPECT_EQ(e.rfind("t.scn:7:11: error: part 'Lid' in contact 'T' is not a closed surface: ", 0), 0u) << e;
  EXPECT_EQ(error_of(head + "Set P#1 add Block;\nContact T P#1 P;\n", {dir.path().string()}), "(no error)");
}
