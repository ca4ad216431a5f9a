// The parser on every statement of the paper's three scripts (Tables 1, 2 and 4 as
// committed in scripts/), and on the language's other forms: case, glued tokens, the
// joint list ended by the next statement, the shapes beyond the paper's.

#include <gtest/gtest.h>

#include "tests/visual/script_files.h"
#include "visual/script/parser.h"

namespace bv = bondsim::visual;
namespace ast = bondsim::visual::ast;
namespace bt = bondsim::testing;
using Kind = ast::TransformStep::Kind;

namespace {

ast::Script parse_file(const std::string& name) {
  const auto path = bt::paper_script(name);
  return bv::parse_script_text(bt::read_text(path), path.string());
}

ast::Script parse(const std::string& text) { return bv::parse_script_text(text, "t.scn"); }

template <class T>
const T& nth(const ast::Script& s, std::size_t i) {
  return std::get<T>(s.statements.at(i));
}

void expect_step(const ast::TransformStep& step, Kind kind, double a, double b, double c) {
  EXPECT_EQ(step.kind, kind);
  EXPECT_EQ(step.values, Eigen::Vector3d(a, b, c));
}

}  // namespace

TEST(ParserPaperScripts, Table1ImpactPendulumV1) {
  const ast::Script s = parse_file("impact_pendulum_v1.scn");
  EXPECT_EQ(s.system.keyword, "Project");
  EXPECT_EQ(s.system.name, "Impact_Pendulum");
  ASSERT_EQ(s.system.transform.steps.size(), 1u);
  expect_step(s.system.transform.steps[0], Kind::Euler, -90, 0, 0);
  ASSERT_EQ(s.system.joints.size(), 1u);
  EXPECT_EQ(s.system.joints[0].index, 1);
  EXPECT_EQ(s.system.joints[0].type, bv::JointType::Revolute);
  EXPECT_EQ(s.system.joints[0].axis, 2);
  EXPECT_TRUE(s.system.joints[0].offset.steps.empty());
  EXPECT_TRUE(s.system.initial.empty());
  EXPECT_TRUE(s.system.maximum.empty());

  ASSERT_EQ(s.statements.size(), 16u);
  const auto& c170 = nth<ast::ShapeDecl>(s, 0);
  EXPECT_EQ(c170.keyword, "cube");
  EXPECT_EQ(c170.name, "T0000170");
  EXPECT_EQ(std::get<ast::Cube>(c170.shape).size, Eigen::Vector3d(40, 20, 4.16));
  EXPECT_EQ(std::get<ast::Cube>(nth<ast::ShapeDecl>(s, 2).shape).size, Eigen::Vector3d(5, 20, 21.68));
  const auto& c173 = std::get<ast::Cylinder>(nth<ast::ShapeDecl>(s, 3).shape);
  EXPECT_EQ(c173.diameter, 5.0);
  EXPECT_EQ(c173.resolution, 16);
  EXPECT_EQ(c173.length, 20.0);

  const auto& base = nth<ast::SetDecl>(s, 4);
  EXPECT_EQ(base.target.text, "Base");
  EXPECT_FALSE(base.target.body_index);
  ASSERT_EQ(base.items.size(), 4u);
  EXPECT_EQ(base.items[0].ref.text, "T0000170");
  expect_step(base.items[0].transform.steps.at(0), Kind::Shift, -28, -10, 10.84);
  expect_step(base.items[1].transform.steps.at(0), Kind::Shift, -28, -10, -15);
  expect_step(base.items[2].transform.steps.at(0), Kind::Shift, -28, -10, -10.84);
  ASSERT_EQ(base.items[3].transform.steps.size(), 2u);
  expect_step(base.items[3].transform.steps[0], Kind::Shift, -28, 0, 0);
  expect_step(base.items[3].transform.steps[1], Kind::Euler, 0, -90, 0);

  EXPECT_EQ(std::get<ast::Cube>(nth<ast::ShapeDecl>(s, 5).shape).size, Eigen::Vector3d(50, 1500, 500));
  const auto& ground = nth<ast::SetDecl>(s, 6);  // "shift x173.648 y-500": glued values
  expect_step(ground.items.at(0).transform.steps.at(0), Kind::Shift, 173.648, -500, 0);

  const auto& system_set = nth<ast::SetDecl>(s, 7);
  EXPECT_EQ(system_set.target.name, "Impact_Pendulum");
  ASSERT_EQ(system_set.items.size(), 2u);
  EXPECT_EQ(system_set.items[1].ref.text, "Ground");
  EXPECT_TRUE(system_set.items[1].transform.steps.empty());

  const auto& r0 = nth<ast::RenderDecl>(s, 8);
  EXPECT_EQ(r0.body.text, "Impact_Pendulum");
  EXPECT_EQ(*r0.color, Eigen::Vector3d(0.91, 0, 0));

  const auto& rod = std::get<ast::Cylinder>(nth<ast::ShapeDecl>(s, 9).shape);
  EXPECT_EQ(rod.diameter, 21.68);
  EXPECT_EQ(rod.length, 1000.0);
  const auto& pendulum = nth<ast::SetDecl>(s, 12);
  expect_step(pendulum.items.at(0).transform.steps.at(0), Kind::Euler, -90, -90, 0);
  expect_step(pendulum.items.at(1).transform.steps.at(0), Kind::Shift, 0, 0, -10.84);  // z-10.84
  expect_step(pendulum.items.at(2).transform.steps.at(0), Kind::Shift, 0, 0, -19);

  const auto& body1 = nth<ast::SetDecl>(s, 13);
  EXPECT_EQ(body1.target.name, "Impact_Pendulum");
  EXPECT_EQ(body1.target.body_index, 1);
  EXPECT_EQ(*nth<ast::RenderDecl>(s, 14).color, Eigen::Vector3d(0.0, 0.6, 0.6));
  EXPECT_EQ(nth<ast::RenderDecl>(s, 14).body.body_index, 1);

  const auto& probe = nth<ast::ProbeDecl>(s, 15);
  EXPECT_EQ(probe.name, "Point1");
  EXPECT_EQ(probe.body.text, "Impact_Pendulum#1");  // "(shift" glued to the name
  EXPECT_EQ(probe.body.body_index, 1);
  expect_step(probe.local.steps.at(0), Kind::Shift, 0, 1000, 0);
  ASSERT_TRUE(probe.refer);
  EXPECT_EQ(probe.refer->text, "Impact_Pendulum");
  EXPECT_FALSE(probe.refer->body_index);
}

TEST(ParserPaperScripts, Table2ImpactPendulumV2) {
  const ast::Script s = parse_file("impact_pendulum_v2.scn");
  EXPECT_EQ(s.system.keyword, "Robot");
  EXPECT_EQ(s.system.name, "Impact_Pendulum");
  expect_step(s.system.transform.steps.at(0), Kind::Euler, -90, 0, 0);
  // No ';' after the joint list: it ends at "Part Ground;".
  ASSERT_EQ(s.system.joints.size(), 1u);
  EXPECT_EQ(s.system.joints[0].axis, 2);
  ASSERT_EQ(s.statements.size(), 8u);
  EXPECT_EQ(nth<ast::PartDecl>(s, 0).name, "Ground");
  EXPECT_EQ(nth<ast::PartDecl>(s, 0).loc.line, 4);
  EXPECT_EQ(nth<ast::PartDecl>(s, 0).scale, 1.0);
  EXPECT_EQ(nth<ast::PartDecl>(s, 1).name, "Base");
  EXPECT_EQ(nth<ast::PartDecl>(s, 2).name, "Pendulum");
  const auto& set0 = nth<ast::SetDecl>(s, 3);
  ASSERT_EQ(set0.items.size(), 2u);
  EXPECT_EQ(set0.items[0].ref.text, "Base");
  ASSERT_EQ(set0.items[0].transform.steps.size(), 2u);
  expect_step(set0.items[0].transform.steps[0], Kind::Shift, 12, -10, 0);
  expect_step(set0.items[0].transform.steps[1], Kind::Euler, 0, -90, 0);
  expect_step(set0.items[1].transform.steps.at(0), Kind::Shift, 173.648, 0, 0);
  EXPECT_EQ(*nth<ast::RenderDecl>(s, 4).color, Eigen::Vector3d(0.91, 0, 0));
  EXPECT_EQ(nth<ast::SetDecl>(s, 5).target.body_index, 1);
  EXPECT_EQ(nth<ast::SetDecl>(s, 5).items.at(0).ref.text, "Pendulum");
  EXPECT_EQ(*nth<ast::RenderDecl>(s, 6).color, Eigen::Vector3d(0, 0.6, 0.6));
  const auto& probe = nth<ast::ProbeDecl>(s, 7);
  EXPECT_EQ(probe.body.body_index, 1);
  expect_step(probe.local.steps.at(0), Kind::Shift, 0, 1000, 0);
  EXPECT_EQ(probe.refer->text, "Impact_Pendulum");
}

TEST(ParserPaperScripts, Table4AbbIrb1600) {
  const ast::Script s = parse_file("abb_irb1600_12.scn");
  EXPECT_EQ(s.system.keyword, "Robot");
  EXPECT_EQ(s.system.name, "ABB_IRB1600_12");
  expect_step(s.system.transform.steps.at(0), Kind::Euler, -90, -90, 90);
  ASSERT_EQ(s.system.joints.size(), 6u);
  const int axes[6] = {2, 1, 1, 0, 1, 0};  // Z y y x y x
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(s.system.joints[k].index, static_cast<int>(k) + 1);
    EXPECT_EQ(s.system.joints[k].axis, axes[k]) << k;
    EXPECT_EQ(s.system.joints[k].type, bv::JointType::Revolute);
  }
  expect_step(s.system.joints[1].offset.steps.at(0), Kind::Shift, 150, 0, 486.5);
  expect_step(s.system.joints[2].offset.steps.at(0), Kind::Shift, 0, 0, 475);
  expect_step(s.system.joints[3].offset.steps.at(0), Kind::Shift, 600, 0, 0);
  EXPECT_TRUE(s.system.joints[4].offset.steps.empty());
  ASSERT_EQ(s.system.initial.size(), 6u);
  for (const auto& v : s.system.initial) EXPECT_EQ(v.value, 0.0);
  ASSERT_EQ(s.system.maximum.size(), 6u);
  const double maxima[6] = {180, 136, 55, 200, 115, 400};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(s.system.maximum[k].value, maxima[k]);

  // 7 Part, 7 Set, 7 Render, 1 Probe.
  ASSERT_EQ(s.statements.size(), 22u);
  const char* suffix[7] = {"1_Body0", "7_Body1", "4_Body2", "5_Body3", "3_Body4", "2_Body5", "6_Body6"};
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ(nth<ast::PartDecl>(s, i).name, std::string("IRB1600_X-120_m2004_rev0_01-") + suffix[i]);
  const double shift_x[7] = {0, 0, -150, -150, -750, -750, -750};
  const double shift_z[7] = {0, 0, -486.5, -961.5, -961.5, -961.5, -961.5};
  const Eigen::Vector3d colors[7] = {{0.89, 0.423, 0.039}, {0.0, 0.6, 0.6}, {0.0, 0.2, 0.8},
                                     {0.89, 0.423, 0.039}, {0.1, 0.1, 1.0}, {1.1, 1.1, 1.1},
                                     {0.1, 0.1, 0.1}};
  for (std::size_t k = 0; k < 7; ++k) {
    const auto& set = nth<ast::SetDecl>(s, 7 + 2 * k);
    EXPECT_EQ(set.target.name, "ABB_IRB1600_12");
    EXPECT_EQ(set.target.body_index.value_or(0), static_cast<int>(k));
    ASSERT_EQ(set.items.size(), 1u);
    EXPECT_EQ(set.items[0].ref.text, nth<ast::PartDecl>(s, k).name);
    if (k < 2) {
      EXPECT_TRUE(set.items[0].transform.steps.empty());
    } else {
      expect_step(set.items[0].transform.steps.at(0), Kind::Shift, shift_x[k], 0, shift_z[k]);
    }
    const auto& render = nth<ast::RenderDecl>(s, 8 + 2 * k);
    EXPECT_EQ(render.body.body_index.value_or(0), static_cast<int>(k));
    EXPECT_EQ(*render.color, colors[k]);  // as written; clamping is the scene's
  }
  const auto& probe = nth<ast::ProbeDecl>(s, 21);
  EXPECT_EQ(probe.body.body_index, 6);
  expect_step(probe.local.steps.at(0), Kind::Shift, 65, 0, 0);
  EXPECT_EQ(probe.refer->text, "ABB_IRB1600_12");
}

TEST(Parser, KeywordsAndAxisLettersAreCaseInsensitive) {
  const ast::Script s = parse(
      "PROJECT P (EULER 0 0 0 SHIFT X 1) JOINT 1 Revolute z joint 2 PRISMATIC Y\n"
      "INITIAL (1 2) MAXIMUM (10 20);\n"
      "CUBE c 1 2 3; Cylinder d DIAMETER 1 LENGTH 2 RESOLUTION 8;\n"
      "SET P#2 ADD c (Shift Z-1 x+2); RENDER P#2 COLOUR 1 0 0; PROBE Q P#2 REFER P#1;");
  ASSERT_EQ(s.system.joints.size(), 2u);
  EXPECT_EQ(s.system.joints[1].type, bv::JointType::Prismatic);
  EXPECT_EQ(s.system.joints[1].axis, 1);
  expect_step(s.system.transform.steps.at(1), Kind::Shift, 1, 0, 0);
  EXPECT_EQ(std::get<ast::Cylinder>(nth<ast::ShapeDecl>(s, 1).shape).resolution, 8);
  expect_step(nth<ast::SetDecl>(s, 2).items.at(0).transform.steps.at(0), Kind::Shift, 2, 0, -1);
  EXPECT_EQ(*nth<ast::RenderDecl>(s, 3).color, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(nth<ast::ProbeDecl>(s, 4).refer->body_index, 1);
  EXPECT_TRUE(nth<ast::ProbeDecl>(s, 4).local.steps.empty());
}

TEST(Parser, JointOnABody) {
  const ast::Script s = parse(
      "Robot R\n  Joint 1 revolute z\n  Joint 2 (shift x 5) revolute y ON 0\n"
      "  Joint 3 prismatic x on 1 Joint 4 revolute z\n  maximum (1 2 3 4);");
  ASSERT_EQ(s.system.joints.size(), 4u);
  EXPECT_EQ(s.system.joints[0].parent, 0);
  EXPECT_EQ(s.system.joints[0].parent_loc.line, 0);  // not written
  EXPECT_EQ(s.system.joints[1].parent, 0);
  EXPECT_EQ(s.system.joints[1].parent_loc.line, 3);
  EXPECT_EQ(s.system.joints[1].parent_loc.column, 37);
  EXPECT_EQ(s.system.joints[2].parent, 1);
  EXPECT_EQ(s.system.joints[3].parent, 3);  // the default: the joint before
  expect_step(s.system.joints[1].offset.steps.at(0), Kind::Shift, 5, 0, 0);
  EXPECT_EQ(s.system.maximum.size(), 4u);
}

TEST(Parser, NamesAreCaseSensitiveAndKeptAsWritten) {
  const ast::Script s = parse("Project Sys; cube Box 1 1 1; set BOX add Box;");
  EXPECT_EQ(nth<ast::SetDecl>(s, 1).target.text, "BOX");
  EXPECT_EQ(nth<ast::SetDecl>(s, 1).items.at(0).ref.text, "Box");
}

TEST(Parser, TransformStepsKeepTheirOrder) {
  const ast::Script s = parse("Project P (euler 1 2 3 shift y 4 euler 5 6 7 shift z 8 x 9);");
  const auto& steps = s.system.transform.steps;
  ASSERT_EQ(steps.size(), 4u);
  expect_step(steps[0], Kind::Euler, 1, 2, 3);
  expect_step(steps[1], Kind::Shift, 0, 4, 0);
  expect_step(steps[2], Kind::Euler, 5, 6, 7);
  expect_step(steps[3], Kind::Shift, 9, 0, 8);
}

TEST(Parser, ShapesBeyondThePaper) {
  const ast::Script s = parse(
      "Project P;\n"
      "sphere s diameter 10 resolution 12;\n"
      "cone k diameter 10 length 20;\n"
      "cone f length 20 top 4 diameter 10 resolution 6;\n"
      "prism p length 5 polygon (0 0 10 0 10 10 0 10);\n"
      "module m vertices (0 0 0 1 0 0 0 1 0 0 0 1) faces ((0 2 1) (0 1 3) (0 3 2) (1 2 3));\n"
      "Part big scale 1000;\n");
  EXPECT_EQ(std::get<ast::Sphere>(nth<ast::ShapeDecl>(s, 0).shape).resolution, 12);
  const auto& k = std::get<ast::Cone>(nth<ast::ShapeDecl>(s, 1).shape);
  EXPECT_EQ(k.top, 0.0);
  EXPECT_EQ(k.resolution, 16);
  const auto& f = std::get<ast::Cone>(nth<ast::ShapeDecl>(s, 2).shape);
  EXPECT_EQ(f.top, 4.0);
  EXPECT_EQ(f.diameter, 10.0);
  EXPECT_EQ(f.resolution, 6);
  const auto& p = std::get<ast::Prism>(nth<ast::ShapeDecl>(s, 3).shape);
  ASSERT_EQ(p.polygon.size(), 4u);
  EXPECT_EQ(p.polygon[2], Eigen::Vector2d(10, 10));
  const auto& m = std::get<ast::Module>(nth<ast::ShapeDecl>(s, 4).shape);
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.faces.size(), 4u);
  EXPECT_EQ(m.faces[1], (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(nth<ast::PartDecl>(s, 5).scale, 1000.0);
}

TEST(Parser, EmptyStatementsAndEndOfFileEndingTheJointList) {
  const ast::Script s = parse(";; Robot R Joint 1 revolute x");
  EXPECT_EQ(s.system.joints.size(), 1u);
  EXPECT_TRUE(s.statements.empty());
}
