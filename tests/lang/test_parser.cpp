// The parser: every statement and expression form of the language, operator precedence,
// and syntax errors with their exact line and column.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/lang/parser.h"

namespace {

using namespace bondsim::lang;
using bondsim::SourceError;

// Prints an expression fully parenthesised, to check the tree's shape.
std::string show(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Number: return e.text;
    case ExprKind::String: return "\"" + e.text + "\"";
    case ExprKind::Name: return e.text;
    case ExprKind::Member: return show(*e.args[0]) + "." + e.text;
    case ExprKind::Call: {
      std::string s = e.text + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) s += (i ? ", " : "") + show(*e.args[i]);
      return s + ")";
    }
    case ExprKind::Unary: return std::string(e.un == UnOp::Neg ? "(-" : "(not ") + show(*e.args[0]) + ")";
    case ExprKind::Binary: return "(" + show(*e.args[0]) + " " + binop_text(e.bin) + " " + show(*e.args[1]) + ")";
    case ExprKind::Index: {
      std::string s = show(*e.args[0]) + "[";
      for (std::size_t i = 1; i < e.args.size(); ++i) s += (i > 1 ? ", " : "") + show(*e.args[i]);
      return s + "]";
    }
    case ExprKind::Range: return show(*e.args[0]) + ":" + show(*e.args[1]);
    case ExprKind::Matrix: {
      std::string s = "[";
      for (std::size_t r = 0; r < e.rows.size(); ++r) {
        for (std::size_t c = 0; c < e.rows[r].size(); ++c) s += (c ? ", " : "") + show(*e.rows[r][c]);
        if (e.row_form) s += ";";
      }
      return s + "]";
    }
    case ExprKind::Transpose: return show(*e.args[0]) + "'";
  }
  return "?";
}

std::string px(const std::string& text) { return show(*parse_expression(text, "x")); }

TEST(Parser, ExpressionPrecedence) {
  EXPECT_EQ(px("1 + 2 * 3 - 4 / 5"), "((1 + (2 * 3)) - (4 / 5))");
  EXPECT_EQ(px("-a^2"), "(-(a ^ 2))");
  EXPECT_EQ(px("a^b^c"), "(a ^ (b ^ c))");
  EXPECT_EQ(px("2^-1"), "(2 ^ (-1))");
  EXPECT_EQ(px("a < b and not c >= d or e == f"), "(((a < b) and (not (c >= d))) or (e == f))");
  EXPECT_EQ(px("x<-1"), "(x < (-1))");  // not a bond arrow inside an expression
  EXPECT_EQ(px("a != b"), "(a != b)");
  EXPECT_EQ(px("-a * b"), "((-a) * b)");
}

TEST(Parser, PostfixForms) {
  EXPECT_EQ(px("robot.link2.w.f"), "robot.link2.w.f");
  EXPECT_EQ(px("tf.p1.e[2]"), "tf.p1.e[2]");
  EXPECT_EQ(px("M[1, 2:3]"), "M[1, 2:3]");
  EXPECT_EQ(px("R' * v"), "(R' * v)");
  EXPECT_EQ(px("if(x > 0, cross(a, b), [0, 0, 0])"), "if((x > 0), cross(a, b), [0, 0, 0])");
  EXPECT_EQ(px("[1, 0; 0, 1]"), "[1, 0;0, 1;]");
  EXPECT_EQ(px("[1, 2, 3;]"), "[1, 2, 3;]");
  EXPECT_EQ(px("mesh_volume(\"Body0\")"), "mesh_volume(\"Body0\")");
  EXPECT_EQ(px("f()"), "f()");
}

const char* kEverything = R"(import mechanics;
import "lib/other.bgm";
component Body {
  parameter m = 1;
  port w [3];
  port v [n] out;
  input u [3];
  input g = 9.81;
  signal s = 2 * m;
  variable z [3] = 0 "m";
  state R [3, 3] = eye(3);
  equation der(R) = R * skew(w.f);
  output x_m = z[1];
  I mass (m, f0 = 0);
  0 j [3];
  1 k;
  bond w -> j -> mass;
  bond k <- j;
  annotate rigid_body (mass_kg = m, joint = 2, part = "P");
}
model top {
  Body b (m = 2);
  ipc ring (server = "", interval = 0.05) {
    send q1_rad = b.s;
    receive Point1_x_mm;
    receive Point1_y_mm = 1;
  }
  ipc { }
  run (t_end = 25, rtol = 1e-8);
}
)";

TEST(Parser, EveryStatement) {
  const FileAst f = parse(kEverything, "all.bgm");
  ASSERT_EQ(f.imports.size(), 2u);
  EXPECT_EQ(f.imports[0].target, "mechanics");
  EXPECT_FALSE(f.imports[0].quoted);
  EXPECT_EQ(f.imports[1].target, "lib/other.bgm");
  EXPECT_TRUE(f.imports[1].quoted);
  ASSERT_EQ(f.components.size(), 2u);
  const ComponentDef& body = f.components[0];
  EXPECT_FALSE(body.is_model);
  EXPECT_EQ(body.name, "Body");
  const std::vector<StmtKind> kinds = {StmtKind::Parameter, StmtKind::Port, StmtKind::Port, StmtKind::Input,
                                       StmtKind::Input, StmtKind::Signal, StmtKind::Variable, StmtKind::State,
                                       StmtKind::Equation, StmtKind::Output, StmtKind::Instance,
                                       StmtKind::Instance, StmtKind::Instance, StmtKind::Bond, StmtKind::Bond,
                                       StmtKind::Annotate};
  ASSERT_EQ(body.body.size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(body.body[i].kind, kinds[i]) << i;
  const auto& b = body.body;
  EXPECT_EQ(b[1].name, "w");
  EXPECT_EQ(b[1].shape.size(), 1u);
  EXPECT_FALSE(b[1].port_out);
  EXPECT_TRUE(b[2].port_out);
  EXPECT_EQ(b[3].shape.size(), 1u);
  EXPECT_EQ(b[4].value->number, 9.81);
  EXPECT_EQ(b[6].unit, "m");
  EXPECT_EQ(b[7].shape.size(), 2u);
  EXPECT_EQ(show(*b[8].lhs), "der(R)");
  EXPECT_EQ(show(*b[8].value), "(R * skew(w.f))");
  EXPECT_EQ(b[10].type, "I");
  EXPECT_EQ(b[10].name, "mass");
  ASSERT_EQ(b[10].args.size(), 2u);
  EXPECT_EQ(b[10].args[0].name, "");  // positional: the element's main parameter
  EXPECT_EQ(b[10].args[1].name, "f0");
  EXPECT_EQ(b[11].type, "0");
  EXPECT_EQ(b[12].type, "1");
  EXPECT_EQ(b[13].chain.size(), 3u);
  EXPECT_EQ(b[13].forward, (std::vector<bool>{true, true}));
  EXPECT_EQ(b[14].forward, (std::vector<bool>{false}));
  EXPECT_EQ(b[15].name, "rigid_body");
  EXPECT_EQ(b[15].args.size(), 3u);
  const ComponentDef& top = f.components[1];
  EXPECT_TRUE(top.is_model);
  ASSERT_EQ(top.body.size(), 4u);
  const Stmt& ipc = top.body[1];
  EXPECT_EQ(ipc.kind, StmtKind::Ipc);
  EXPECT_EQ(ipc.name, "ring");
  EXPECT_EQ(ipc.args.size(), 2u);
  EXPECT_EQ(ipc.sends.size(), 1u);
  ASSERT_EQ(ipc.receives.size(), 2u);
  EXPECT_EQ(ipc.receives[0].value, nullptr);
  EXPECT_NE(ipc.receives[1].value, nullptr);
  EXPECT_EQ(top.body[2].kind, StmtKind::Ipc);
  EXPECT_EQ(top.body[3].kind, StmtKind::Run);
  // Locations: the statement's first token.
  EXPECT_EQ(b[10].loc.line, 14);
  EXPECT_EQ(b[10].loc.column, 3);
  EXPECT_EQ(b[10].name_loc.column, 5);
}

void expect_syntax_error(const std::string& text, int line, int col, const std::string& found,
                         const std::string& expected) {
  try {
    parse(text, "s.bgm");
    FAIL() << "no error for:\n" << text;
  } catch (const SourceError& e) {
    const std::string w = e.what();
    EXPECT_EQ(e.where().line, line) << w;
    EXPECT_EQ(e.where().column, col) << w;
    EXPECT_NE(w.find("found " + found), std::string::npos) << w;
    EXPECT_NE(w.find("expected " + expected), std::string::npos) << w;
  }
}

TEST(Parser, SyntaxErrorsWithLineAndColumn) {
  // A missing ';' is reported just after the token it should follow.
  expect_syntax_error("model m {\n  R r (R = 1)\n}", 2, 14, "'}'", "';' after ')'");
  expect_syntax_error("model m {\n  parameter k = 2\n\n  parameter c = 3;\n}", 2, 18, "'parameter'",
                      "';' after number 2");
  expect_syntax_error("model m { bond a b; }", 1, 18, "'b'", "'->' or '<-'");
  expect_syntax_error("model m { bond a -> ; }", 1, 21, "';'", "a bond end");
  expect_syntax_error("thing x;", 1, 1, "'thing'", "'import', 'component' or 'model'");
  expect_syntax_error("model m {\n  parameter k 3;\n}", 2, 15, "number 3", "'='");
  expect_syntax_error("model m { signal s = 2 * ; }", 1, 26, "';'", "an expression");
  expect_syntax_error("model m { signal s = (1 + 2; }", 1, 28, "';'", "')'");
  expect_syntax_error("model m {\n  2 j;\n}", 2, 3, "number 2", "a statement");
  expect_syntax_error("model m { R (R = 1); }", 1, 13, "'('", "a name for the 'R' instance");
  expect_syntax_error("model m { R r (R = 1, 2); }", 1, 23, "number 2", "a named argument");
  expect_syntax_error("model m { signal s = a < b < c; }", 1, 28, "'<'", "no second comparison");
  expect_syntax_error("model m {", 1, 10, "end of file", "'}' to close model m");
  expect_syntax_error("model bond { }", 1, 7, "statement word 'bond'", "another name");
  expect_syntax_error("model m { import x; }", 1, 11, "'import'", "a statement");
  expect_syntax_error("model m { ipc { other x; } }", 1, 17, "'other'", "'send', 'receive' or '}'");
  expect_syntax_error("model m { signal s = []; }", 1, 23, "']'", "at least one element");
  expect_syntax_error("model m { port p [3, 3]; }", 1, 16, "a matrix shape", "one dimension");
  expect_syntax_error("model m { output y = (1:2); }", 1, 24, "':'", "')'");  // ranges only inside v[...]
}

}  // namespace
