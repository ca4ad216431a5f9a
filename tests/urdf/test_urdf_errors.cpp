// The importer's errors: each names the file, the line and column of the element and
// what was expected; and a failed import writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "bondsim/importers/urdf/import_urdf.h"
#include "bondsim/importers/urdf/kinematic_tree.h"

namespace fs = std::filesystem;
using namespace bondsim::importers::urdf;

namespace {

// A two-link robot with a place for one more element in each link and joint.
std::string robot(const std::string& extra_links, const std::string& joints) {
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"r\">\n"
         "  <link name=\"base\"/>\n"
         "  <link name=\"a\">\n"
         "    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
         "  </link>\n" +
         extra_links + joints + "</robot>\n";
}

const std::string kJointBaseA =
    "  <joint name=\"ja\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>\n"
    "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";

std::string error_of(const std::string& text) {
  try {
    build_tree(read_document_text(text, "t.urdf"));
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("urdf_errors_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(UrdfErrors, MalformedXmlNamesTheLine) {
  // tinyxml2 reports a mismatched end tag at the element it fails to close.
  std::string e = error_of("<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n");
  EXPECT_NE(e.find("t.urdf:2: error: malformed XML (XML_ERROR_MISMATCHED_ELEMENT: XMLElement name=link)"),
            std::string::npos)
      << e;
  e = error_of("<robot name=\"r\">\n  <link name=\"a\"/>\n\n  <joint name=\"j type=\"fixed\"/>\n</robot>\n");
  EXPECT_NE(e.find("t.urdf:4: error: malformed XML"), std::string::npos) << e;
}

TEST(UrdfErrors, UnknownJointType) {
  const std::string e = error_of(robot("", "  <joint name=\"ja\" type=\"hinge\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:7:3: error: unknown joint type 'hinge' in <joint name=\"ja\">"), std::string::npos) << e;
}

TEST(UrdfErrors, PlanarJointIsRefused) {
  const std::string e = error_of(robot("", "  <joint name=\"ja\" type=\"planar\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:7:3: error: found joint type 'planar'"), std::string::npos) << e;
}

TEST(UrdfErrors, FloatingJointOnlyAtTheRoot) {
  const std::string b =
      "  <link name=\"b\">\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
      "  </link>\n";
  const std::string e = error_of(robot(b, kJointBaseA +
                                             "  <joint name=\"jf\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:12:3: error: found a floating joint 'jf' that is not the root link's only joint"),
            std::string::npos)
      << e;
}

TEST(UrdfErrors, LinkReachedTwice) {
  const std::string b = "  <link name=\"b\"/>\n";
  const std::string e = error_of(robot(b, kJointBaseA +
                                             "  <joint name=\"jb\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:10:3: error: link 'a' reached twice, by joint 'ja' and by joint 'jb'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("note: joint 'ja' is at 8:3"), std::string::npos) << e;
}

TEST(UrdfErrors, KinematicLoop) {
  // base -> a -> b -> c -> b would reach b twice; a loop that closes on itself is b <-> c
  // with neither reached from the root.
  const std::string links = "  <link name=\"b\"/>\n  <link name=\"c\"/>\n";
  const std::string e =
      error_of(robot(links, kJointBaseA + "  <joint name=\"jbc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
                                          "  <joint name=\"jcb\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n"));
  EXPECT_NE(e.find("error: a kinematic loop through link 'b'"), std::string::npos) << e;
  EXPECT_NE(e.find("t.urdf:12:3"), std::string::npos) << e;
}

TEST(UrdfErrors, NonPositiveDefiniteInertia) {
  const std::string bad =
      "  <link name=\"bad\">\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
      "  </link>\n";
  const std::string e = error_of(robot(bad, kJointBaseA +
                                               "  <joint name=\"jbad\" type=\"fixed\"><parent link=\"a\"/><child link=\"bad\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:8:5: error: found an inertia that is not positive definite in link 'bad' (eigenvalues -1,"),
            std::string::npos)
      << e;
}

TEST(UrdfErrors, MasslessMovingLinkIsRejected) {
  const std::string e = error_of(
      robot("  <link name=\"empty\"/>\n",
            kJointBaseA + "  <joint name=\"je\" type=\"continuous\"><parent link=\"a\"/><child link=\"empty\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:10:3: error: joint 'je' moves link 'empty', which has no mass"), std::string::npos) << e;
}

TEST(UrdfErrors, MasslessFixedLinkIsMerged) {
  const Tree tree = build_tree(read_document_text(
      robot("  <link name=\"empty\"/>\n",
            kJointBaseA + "  <joint name=\"je\" type=\"fixed\"><parent link=\"a\"/><child link=\"empty\"/></joint>\n"),
      "t.urdf"));
  ASSERT_EQ(tree.bodies.size(), 2u);
  EXPECT_EQ(tree.bodies[1].links.size(), 2u);
}

TEST(UrdfErrors, JointNamesAMissingLink) {
  const std::string e =
      error_of(robot("", "  <joint name=\"ja\" type=\"fixed\"><parent link=\"base\"/><child link=\"nope\"/></joint>\n"));
  EXPECT_NE(e.find("t.urdf:7:3: error: joint 'ja' names link 'nope'"), std::string::npos) << e;
}

TEST(UrdfErrors, BadNumber) {
  const std::string e = error_of(
      "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"1kg\"/></inertial>\n  </link>\n</robot>\n");
  EXPECT_NE(e.find("t.urdf:3:15: error: found '1kg' in attribute value of <mass>, expected a decimal number"),
            std::string::npos)
      << e;
}

TEST(UrdfErrors, MimicOfAMissingJoint) {
  const std::string e = error_of(robot(
      "", "  <joint name=\"ja\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/><mimic joint=\"zz\"/></joint>\n"));
  EXPECT_NE(e.find("error: joint 'ja' mimics 'zz', expected a movable joint of the robot"), std::string::npos) << e;
}

TEST(UrdfErrors, MissingMeshListsEveryPlaceSearchedAndWritesNothing) {
  TempDir dir;
  const std::string mesh_link =
      "  <link name=\"m\">\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
      "    <visual><geometry><mesh filename=\"package://kit/meshes/m.stl\"/></geometry></visual>\n"
      "  </link>\n";
  write(dir.path() / "r.urdf",
        robot(mesh_link, kJointBaseA + "  <joint name=\"jm\" type=\"fixed\"><parent link=\"a\"/><child link=\"m\"/></joint>\n"));
  ImportOptions options;
  options.urdf = dir.path() / "r.urdf";
  options.out = dir.path() / "out";
  options.packages = {{"kit", dir.path() / "kit_here"}, {"other", dir.path() / "other"}};
  options.ros_package_path = {dir.path() / "ros1", dir.path() / "ros2"};
  std::string e;
  try {
    import_urdf(options);
  } catch (const bondsim::SourceError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("r.urdf:9:23: error: mesh 'package://kit/meshes/m.stl' not found"), std::string::npos) << e;
  for (const fs::path& p : {dir.path() / "kit_here/meshes/m.stl", dir.path() / "ros1/kit/meshes/m.stl",
                            dir.path() / "ros2/kit/meshes/m.stl"}) {
    EXPECT_NE(e.find("note: searched " + p.string()), std::string::npos) << e;
  }
  EXPECT_EQ(e.find("other"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "a failed import wrote its folder";
}

TEST(UrdfErrors, CsvInputsNeedTheirColumns) {
  TempDir dir;
  write(dir.path() / "r.urdf", robot("", kJointBaseA));
  write(dir.path() / "drive.csv", "t_s,q2_rad\n0,0\n1,1\n");
  write(dir.path() / "short.csv", "t_s\n0\n1\n");
  ImportOptions options;
  options.urdf = dir.path() / "r.urdf";
  options.out = dir.path() / "out";
  auto error = [&] {
    try {
      import_urdf(options);
    } catch (const bondsim::SourceError& err) {
      return std::string(err.what());
    }
    return std::string("(no error)");
  };
  options.drive = dir.path() / "drive.csv";
  std::string e = error();
  EXPECT_NE(e.find("drive.csv:1:5: error: found column 'q2_rad' in the drive file, expected t_s, q1_rad"),
            std::string::npos)
      << e;
  options.drive = dir.path() / "short.csv";
  e = error();
  EXPECT_NE(e.find("short.csv:1:1: error: found no column q1_rad (joint 'ja') in the drive file"), std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "a failed import wrote its folder";
}

TEST(UrdfErrors, MimicJointCarryingItsLeaderHasNoScene) {
  // ja follows jb, which ja's own body carries: no script order puts both leaders and
  // parents first.
  TempDir dir;
  const std::string b =
      "  <link name=\"b\">\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
      "  </link>\n";
  write(dir.path() / "r.urdf",
        robot(b, "  <joint name=\"ja\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/>\n"
                 "    <mimic joint=\"jb\" multiplier=\"2\"/></joint>\n"
                 "  <joint name=\"jb\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"));
  ImportOptions options;
  options.urdf = dir.path() / "r.urdf";
  options.out = dir.path() / "out";
  std::string e;
  try {
    import_urdf(options);
  } catch (const bondsim::SourceError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("r.urdf:10:3: error: mimic joint 'ja' moves its own leader 'jb', expected a leader that is not "
                   "carried by the joint that follows it"),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// The success path end to end (so that the sanitizer build runs the writers too): every
// fixture imports, with its files in place; the contents are checked against Pinocchio by
// check_import.py.
TEST(UrdfImport, FixturesWriteModelSceneAndParts) {
  TempDir dir;
  for (const char* name : {"tilted_chain", "prismatic", "mimic", "floating", "gripper"}) {
    ImportOptions options;
    options.urdf = fs::path(BONDSIM_URDF_FIXTURES) / (std::string(name) + ".urdf");
    options.out = dir.path() / name;
    const ImportResult r = import_urdf(options);
    EXPECT_TRUE(fs::is_regular_file(r.model)) << name;
    EXPECT_TRUE(fs::is_regular_file(r.scene)) << name;
    EXPECT_EQ(fs::exists(options.out / "parts"), r.parts > 0) << name;
  }
  std::ifstream scene(dir.path() / "tilted_chain" / "tilted_chain.scn");
  const std::string text((std::istreambuf_iterator<char>(scene)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Part tilted_chain_link3_2 scale 1000;"), std::string::npos) << text;
  EXPECT_NE(text.find("Probe tip tilted_chain#3"), std::string::npos) << text;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "tilted_chain" / "parts" / "tilted_chain_link3_2.stl"));
  // The tree's joints name their bodies; the mimic joints follow (check_import.py checks
  // the frames against Pinocchio).
  std::ifstream gripper(dir.path() / "gripper" / "gripper.scn");
  const std::string g((std::istreambuf_iterator<char>(gripper)), std::istreambuf_iterator<char>());
  EXPECT_NE(g.find(" revolute z on 1 follows 1 times 0.5 plus 11.459155902616466\n"), std::string::npos) << g;
  EXPECT_NE(g.find(" prismatic y on 2\n"), std::string::npos) << g;
  EXPECT_NE(g.find(" prismatic y on 2 follows 4 times -1 plus 10\n"), std::string::npos) << g;
  EXPECT_NE(g.find(" prismatic x on 2 follows 1 times 0.3490658503988659 plus -5\n"), std::string::npos) << g;
  EXPECT_NE(g.find(" revolute x on 0\n"), std::string::npos) << g;
  EXPECT_NE(g.find("  maximum (171.88733853924697 114.59155902616465 40 114.59155902616465)\n"), std::string::npos) << g;
}
