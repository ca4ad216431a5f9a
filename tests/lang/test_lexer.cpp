// The lexer: every token kind, positions (1-based line and column), comments, and the
// lexical errors with their exact location.
#include <gtest/gtest.h>

#include "diagnostics/source_error.h"
#include "bondsim/lang/lexer.h"

namespace {

using bondsim::SourceError;
using bondsim::lang::Tok;
using bondsim::lang::tokenize;

std::vector<Tok> kinds(const std::string& text) {
  std::vector<Tok> out;
  for (const auto& t : tokenize(text, "f.bgm")) out.push_back(t.kind);
  return out;
}

TEST(Lexer, EveryPunctuationAndOperator) {
  EXPECT_EQ(kinds("( ) [ ] { } , ; : . = == != < <= > >= + - * / ^ ' -> <-"),
            (std::vector<Tok>{Tok::LParen, Tok::RParen, Tok::LBracket, Tok::RBracket, Tok::LBrace,
                              Tok::RBrace, Tok::Comma, Tok::Semicolon, Tok::Colon, Tok::Dot,
                              Tok::Assign, Tok::Eq, Tok::Ne, Tok::Lt, Tok::Le, Tok::Gt, Tok::Ge,
                              Tok::Plus, Tok::Minus, Tok::Star, Tok::Slash, Tok::Caret, Tok::Quote,
                              Tok::Arrow, Tok::BackArrow, Tok::End}));
}

TEST(Lexer, NumbersIdentifiersStrings) {
  const auto t = tokenize("x_1 3 2.5 .5 1e-3 4.E+2 \"IRB1600 \\\"part\\\"\"", "f.bgm");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[0].kind, Tok::Ident);
  EXPECT_EQ(t[0].text, "x_1");
  EXPECT_DOUBLE_EQ(t[1].number, 3);
  EXPECT_DOUBLE_EQ(t[2].number, 2.5);
  EXPECT_DOUBLE_EQ(t[3].number, 0.5);
  EXPECT_DOUBLE_EQ(t[4].number, 1e-3);
  EXPECT_DOUBLE_EQ(t[5].number, 400);
  EXPECT_EQ(t[6].kind, Tok::String);
  EXPECT_EQ(t[6].text, "IRB1600 \"part\"");
}

TEST(Lexer, PositionsSkipCommentsAndCountLinesAndColumns) {
  const auto t = tokenize("// comment\n  a /* block\n comment */ b\n\tc", "m.bgm");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].loc.line, 2);
  EXPECT_EQ(t[0].loc.column, 3);
  EXPECT_EQ(t[1].loc.line, 3);
  EXPECT_EQ(t[1].loc.column, 13);
  EXPECT_EQ(t[2].loc.line, 4);
  EXPECT_EQ(t[2].loc.column, 2);
  EXPECT_EQ(t[2].loc.file, "m.bgm");
}

void expect_error(const std::string& text, int line, int col, const std::string& fragment) {
  try {
    tokenize(text, "e.bgm");
    FAIL() << "no error for: " << text;
  } catch (const SourceError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, col) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("e.bgm:" + std::to_string(line) + ":" + std::to_string(col) + ": error: ", 0), 0u)
        << e.what();
  }
}

TEST(Lexer, ErrorsNameLineAndColumn) {
  expect_error("a\n  b $", 2, 5, "found '$'");
  expect_error("x = \"open", 1, 5, "unterminated string");
  expect_error("/* never closed", 1, 1, "unterminated comment");
  expect_error("1e+", 1, 1, "exponent");
  expect_error("  12abc", 1, 5, "right after number 12");
  expect_error("\"bad \\q\"", 1, 6, "escape");
  expect_error("a ! b", 1, 3, "found '!'");
}

}  // namespace
