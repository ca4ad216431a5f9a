// Every syntax error the parser reports, each with its exact FILE:LINE:COL and text:
// unknown keyword, bad number, unterminated statement and transform, joint numbering,
// and the value checks a single statement can make.

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/visual/script_files.h"
#include "visual/script/parser.h"

namespace bv = bondsim::visual;

namespace {

std::string error_of(const std::string& text) {
  try {
    bv::parse_script_text(text, "t.scn");
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ParserErrors, UnknownKeyword) {
  EXPECT_EQ(error_of("Project P;\n  Cuboid A 1 2 3;"),
            "t.scn:2:3: error: unknown keyword 'Cuboid', expected a statement: Project, Robot, "
            "cube, cylinder, sphere, cone, prism, module, Part, Set, Render, Probe or Contact");
  EXPECT_EQ(error_of("Project P;\n12 ;"),
            "t.scn:2:1: error: '12', expected a statement: Project, Robot, cube, cylinder, "
            "sphere, cone, prism, module, Part, Set, Render, Probe or Contact");
}

TEST(ParserErrors, BadNumbers) {
  EXPECT_EQ(error_of("Project P;\ncube A 1 2 3x;"),
            "t.scn:2:12: error: bad number '3x', expected a decimal number");
  EXPECT_EQ(error_of("Project P;\ncube A 1 2 3;\nSet P add A (shift x17a);"),
            "t.scn:3:20: error: bad number '17a' in 'x17a', expected an axis letter and a decimal "
            "number");
  EXPECT_EQ(error_of("Project P;\ncube A 1 two 3;"),
            "t.scn:2:10: error: 'two', expected a positive number (the size along y, mm)");
  EXPECT_EQ(error_of("Project P;\ncube A 1 -2 3;"),
            "t.scn:2:10: error: '-2', expected a positive number (the size along y, mm)");
  EXPECT_EQ(error_of("Project P;\ncylinder C diameter 2 length 3 resolution 7.5;"),
            "t.scn:2:43: error: '7.5', expected a whole number from 3 to 1000 (resolution: "
            "facets around the axis)");
  EXPECT_EQ(error_of("Project P;\nSet P#x add A;"),
            "t.scn:2:5: error: bad body index 'x' in 'P#x', expected a whole number after '#'");
}

TEST(ParserErrors, UnterminatedStatement) {
  EXPECT_EQ(error_of("Project P;\ncube A 1 2 3\ncube B 1 1 1;"),
            "t.scn:3:1: error: 'cube', expected ';' to end the cube statement begun at 2:1");
  EXPECT_EQ(error_of("Project P;\ncube A 1 2 3;\nSet B add A\nRender P color 1 1 1;"),
            "t.scn:4:1: error: 'Render', expected ';' to end the Set statement begun at 3:1");
  EXPECT_EQ(error_of("Project P;\ncube A 1 2 3;\nSet P add A;\nRender P color 1 1 1"),
            "t.scn:4:21: error: end of file, expected ';' to end the Render statement begun at "
            "4:1");
  EXPECT_EQ(error_of("Project P;\ncylinder C diameter 2 length 3\nPart X;"),
            "t.scn:3:1: error: 'Part', expected 'diameter', 'length', 'resolution' or ';' to end "
            "the cylinder statement begun at 2:1");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z;\nProbe Q P#1 (shift x 1) refer P"),
            "t.scn:2:32: error: end of file, expected ';' to end the Probe statement begun at "
            "2:1");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z 12;"),
            "t.scn:1:30: error: '12', expected 'on', 'follows', Joint, initial, maximum or ';' in "
            "the Project statement begun at 1:1");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z on 0 12;"),
            "t.scn:1:35: error: '12', expected 'follows', Joint, initial, maximum or ';' in the "
            "Project statement begun at 1:1");
  EXPECT_EQ(error_of("Project P Joint 1 revolute z initial (0) 12;"),
            "t.scn:1:42: error: '12', expected Joint, initial, maximum or ';' in the Project "
            "statement begun at 1:1");
}

TEST(ParserErrors, UnterminatedTransform) {
  EXPECT_EQ(error_of("Project P (euler -90 0 0;"),
            "t.scn:1:25: error: ';', expected 'shift', 'euler' or ')' to close the transform "
            "opened at 1:11");
  EXPECT_EQ(error_of("Project P;\ncube A 1 1 1;\nSet P add A (shift x 1\n"),
            "t.scn:4:1: error: end of file, expected 'shift', 'euler' or ')' to close the "
            "transform opened at 3:13");
  EXPECT_EQ(error_of("Project P (shift);"),
            "t.scn:1:17: error: ')', expected an axis x, y or z and a distance after 'shift'");
  EXPECT_EQ(error_of("Project P (shift x);"),
            "t.scn:1:19: error: ')', expected a distance (mm) after 'x'");
  EXPECT_EQ(error_of("Project P (euler 1 2);"),
            "t.scn:1:21: error: ')', expected three Euler angles (ZYZ, degrees) after 'euler'");
  EXPECT_EQ(error_of("Project P (shift x 1 X 2);"),
            "t.scn:1:22: error: axis 'X' given twice in one shift, expected each of x, y, z at "
            "most once");
}

TEST(ParserErrors, JointNumbersOutOfOrder) {
  EXPECT_EQ(error_of("Robot R\n  Joint 1 revolute z\n  Joint 3 revolute y\n;"),
            "t.scn:3:9: error: joint 3, expected joint 2 (joints are numbered 1, 2, 3, ... in "
            "order)");
  EXPECT_EQ(error_of("Robot R Joint 0 revolute z;"),
            "t.scn:1:15: error: joint 0, expected joint 1 (joints are numbered 1, 2, 3, ... in "
            "order)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z;\nJoint 2 revolute z;"),
            "t.scn:2:1: error: 'Joint', expected a statement (Joint belongs to the joint list of "
            "the Project or Robot statement, before its ';')");
}

TEST(ParserErrors, JointForms) {
  EXPECT_EQ(error_of("Robot R Joint 1 hinge z;"),
            "t.scn:1:17: error: 'hinge', expected 'revolute' or 'prismatic' (the joint type)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute w;"),
            "t.scn:1:26: error: 'w', expected an axis x, y or z (the joint axis)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute y\n initial (0 0 0);"),
            "t.scn:2:2: error: 3 initial values, expected 2 (one per joint)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z maximum (0);"),
            "t.scn:1:37: error: limit 0, expected a positive limit (the joint moves within "
            "-limit..+limit)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z maximum (1) maximum (2);"),
            "t.scn:1:40: error: second 'maximum' list, expected one (the first is at 1:28)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z initial 0;"),
            "t.scn:1:36: error: '0', expected '(' after 'initial'");
}

TEST(ParserErrors, JointOnABodyThatIsNotEarlier) {
  EXPECT_EQ(error_of("Robot R\n  Joint 1 revolute z\n  Joint 2 revolute y\n"
                     "  Joint 3 (shift x 1) revolute x on 3;"),
            "t.scn:4:37: error: body 3 after 'on', expected a body from 0 to 2 (joint 3 hangs on "
            "the base, 0, or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute y on 7;"),
            "t.scn:1:50: error: body 7 after 'on', expected a body from 0 to 1 (joint 2 hangs on "
            "the base, 0, or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z on 1;"),
            "t.scn:1:31: error: body 1 after 'on', expected body 0 (joint 1 hangs on the base, 0, "
            "or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z on -1;"),
            "t.scn:1:31: error: '-1' after 'on', expected body 0 (joint 1 hangs on the base, 0, "
            "or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z on 0.5;"),
            "t.scn:1:50: error: '0.5' after 'on', expected a body from 0 to 1 (joint 2 hangs on "
            "the base, 0, or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z on R#1;"),
            "t.scn:1:50: error: 'R#1', expected a body from 0 to 1 after 'on' (joint 2 hangs on "
            "the base, 0, or on an earlier joint's body)");
  EXPECT_EQ(error_of("Robot R Joint 1 revolute z Joint 2 revolute z on;"),
            "t.scn:1:49: error: ';', expected a body from 0 to 1 after 'on' (joint 2 hangs on "
            "the base, 0, or on an earlier joint's body)");
}

TEST(ParserErrors, SystemStatement) {
  EXPECT_EQ(error_of("cube A 1 1 1;"),
            "t.scn:1:14: error: end of file, expected a Project or Robot statement (the system "
            "and its joints)");
  EXPECT_EQ(error_of("cube A 1 1 1;\nSet A2 add A;\nProject P;"),
            "t.scn:2:1: error: 'Set', expected a Project or Robot statement before it (Set names "
            "the bodies of the system)");
  EXPECT_EQ(error_of("Project P;\nRobot Q;"),
            "t.scn:2:1: error: 'Robot', expected one Project or Robot statement per script (the "
            "first is at 1:1)");
  EXPECT_EQ(error_of("Project ;"), "t.scn:1:9: error: ';', expected a system name after 'Project'");
}

TEST(ParserErrors, Names) {
  EXPECT_EQ(error_of("Project P;\ncube set 1 1 1;"),
            "t.scn:2:6: error: keyword 'set', expected a name for the cube");
  EXPECT_EQ(error_of("Project P;\ncube A#1 1 1 1;"),
            "t.scn:2:6: error: 'A#1', expected a name for the cube without '#' ('#k' names body "
            "k of the system)");
  EXPECT_EQ(error_of("Project P;\nSet P add ;"),
            "t.scn:2:11: error: ';', expected a shape, part or set name to add");
  EXPECT_EQ(error_of("Project P;\nSet P with A;"), "t.scn:2:7: error: 'with', expected 'add' after the set's name");
  EXPECT_EQ(error_of("Project P;\nRender P colour 1 0;"),
            "t.scn:2:20: error: ';', expected three numbers r g b (0 to 1) after 'color'");
}

TEST(ParserErrors, ShapeOptions) {
  EXPECT_EQ(error_of("Project P;\ncylinder C diameter 2;"),
            "t.scn:2:22: error: ';', expected 'length' before the end of the cylinder statement "
            "begun at 2:1");
  EXPECT_EQ(error_of("Project P;\ncylinder C length 2 length 3 diameter 1;"),
            "t.scn:2:21: error: 'length' given twice, expected each of 'diameter', 'length', "
            "'resolution' at most once");
  EXPECT_EQ(error_of("Project P;\nsphere S diameter 2 resolution 2;"),
            "t.scn:2:32: error: '2', expected a whole number from 3 to 1000 (resolution: facets "
            "around the axis)");
  EXPECT_EQ(error_of("Project P;\nprism Q length 1 polygon (0 0 1 0 1);"),
            "t.scn:2:35: error: an x without its y, expected the polygon as pairs x y");
  EXPECT_EQ(error_of("Project P;\nprism Q length 1 polygon (0 0 1 0);"),
            "t.scn:2:27: error: 2 polygon points, expected at least 3");
  EXPECT_EQ(error_of("Project P;\nmodule M vertices (0 0 0 1 0 0 0 1 0) faces ((0 1 3));"),
            "t.scn:2:51: error: '3', expected a vertex index from 0 to 2");
  EXPECT_EQ(error_of("Project P;\nmodule M vertices (0 0 0 1 0 0 0 1 0) faces ((0 1));"),
            "t.scn:2:46: error: a face of 2 vertices, expected at least 3");
  EXPECT_EQ(error_of("Project P;\nmodule M faces ((0 1 2));"),
            "t.scn:2:10: error: 'faces', expected 'vertices' after the module's name");
  EXPECT_EQ(error_of("Project P;\nPart X scale 0;"),
            "t.scn:2:14: error: '0', expected a positive number (scale: the factor that turns the "
            "file's units into mm)");
}

TEST(ParserErrors, DamagedPaperScriptsFailWithALocatedError) {
  // Every truncation and every one-character deletion of the paper's scripts either
  // parses or is a SourceError located inside the text: never another exception, never
  // a crash (the sanitizer build runs this too).
  for (const char* name : {"impact_pendulum_v1.scn", "impact_pendulum_v2.scn", "abb_irb1600_12.scn"}) {
    const std::string text = bondsim::testing::read_text(bondsim::testing::paper_script(name));
    ASSERT_FALSE(text.empty()) << name;
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    auto check = [&](const std::string& damaged, std::size_t at) {
      try {
        bv::parse_script_text(damaged, "t.scn");
      } catch (const bondsim::SourceError& e) {
        EXPECT_GE(e.where().line, 1) << name << " @" << at;
        EXPECT_LE(e.where().line, lines) << name << " @" << at;
        EXPECT_GE(e.where().column, 1) << name << " @" << at;
      }
    };
    for (std::size_t n = 0; n < text.size(); ++n) check(text.substr(0, n), n);
    for (std::size_t i = 0; i < text.size(); ++i) check(text.substr(0, i) + text.substr(i + 1), i);
  }
}
