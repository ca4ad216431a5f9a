// The scene-script lexer: words, numbers, punctuation, comments, glued tokens, locations
// and its two errors (bad number, unexpected character).

#include <gtest/gtest.h>

#include "visual/script/lexer.h"

namespace bv = bondsim::visual;
using bv::TokenKind;

namespace {

std::vector<bv::Token> lex(const std::string& text) { return bv::tokenize(text, "t.scn"); }

std::string error_of(const std::string& text) {
  try {
    lex(text);
  } catch (const bondsim::SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Lexer, WordsNumbersAndPunctuationWithLocations) {
  const auto t = lex("Project Impact_Pendulum (euler -90.0 0.0 0.0)\n  Joint 1 revolute Z\n;");
  ASSERT_EQ(t.size(), 14u);
  EXPECT_EQ(t[0].kind, TokenKind::Word);
  EXPECT_EQ(t[0].text, "Project");
  EXPECT_EQ(t[1].text, "Impact_Pendulum");
  EXPECT_EQ(t[2].kind, TokenKind::LParen);
  EXPECT_EQ(t[2].loc.column, 25);
  EXPECT_EQ(t[4].kind, TokenKind::Number);
  EXPECT_EQ(t[4].number, -90.0);
  EXPECT_EQ(t[7].kind, TokenKind::RParen);
  EXPECT_EQ(t[8].text, "Joint");
  EXPECT_EQ(t[8].loc.line, 2);
  EXPECT_EQ(t[8].loc.column, 3);
  EXPECT_EQ(t[9].number, 1.0);
  EXPECT_EQ(t[12].kind, TokenKind::Semicolon);
  EXPECT_EQ(t[12].loc.line, 3);
  EXPECT_EQ(t[12].loc.column, 1);
  EXPECT_EQ(t[13].kind, TokenKind::End);
  EXPECT_EQ(t[0].loc.file, "t.scn");
}

TEST(Lexer, CommentsRunToTheEndOfTheLine) {
  const auto t = lex("!----- Impact_pendulum_V1 -----\ncube A 1 2 3 ; ! a box\n!----- End -----");
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[0].text, "cube");
  EXPECT_EQ(t[0].loc.line, 2);
  EXPECT_EQ(t[5].kind, TokenKind::Semicolon);
  EXPECT_EQ(t[6].kind, TokenKind::End);
}

TEST(Lexer, WindowsLineEndingsAreWhiteSpace) {
  const auto t = lex("Project P\r\n  Joint 1 revolute Z\r\n;\r\n");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[2].text, "Joint");
  EXPECT_EQ(t[2].loc.line, 2);
  EXPECT_EQ(t[2].loc.column, 3);
  EXPECT_EQ(t[5].text, "Z");  // not "Z\r"
  EXPECT_EQ(t[6].loc.line, 3);
}

TEST(Lexer, NamesWithDashesDotsAndBodyIndexAreOneWord) {
  const auto t = lex("IRB1600_X-120_m2004_rev0_01-1_Body0 Impact_Pendulum#1(shift y 1000)");
  EXPECT_EQ(t[0].text, "IRB1600_X-120_m2004_rev0_01-1_Body0");
  EXPECT_EQ(t[1].text, "Impact_Pendulum#1");
  EXPECT_EQ(t[2].kind, TokenKind::LParen);  // a transform glued to a name
  EXPECT_EQ(t[3].text, "shift");
}

TEST(Lexer, GluedAxisValuesStayWordsForTheParser) {
  const auto t = lex("x173.648 y-500 z-10.84");
  ASSERT_EQ(t.size(), 4u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(t[static_cast<std::size_t>(i)].kind, TokenKind::Word);
  EXPECT_EQ(t[1].text, "y-500");
}

TEST(Lexer, NumberForms) {
  const auto t = lex("40.000000 -15 +2 .5 -.25 1e3 2.5E-2 7;");
  const double expected[] = {40.0, -15.0, 2.0, 0.5, -0.25, 1000.0, 0.025, 7.0};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(t[i].kind, TokenKind::Number) << i;
    EXPECT_EQ(t[i].number, expected[i]) << i;
  }
  EXPECT_EQ(t[8].kind, TokenKind::Semicolon);  // "7;" is two tokens
}

TEST(Lexer, BadNumbersAreErrorsAtTheirStart) {
  EXPECT_EQ(error_of("cube A 4.16.0 1 1;"),
            "t.scn:1:8: error: bad number '4.16.0', expected a decimal number");
  EXPECT_EQ(error_of("cube A\n  12ab 1 1;"),
            "t.scn:2:3: error: bad number '12ab', expected a decimal number");
  EXPECT_EQ(error_of("euler 0 -\n90 0"), "t.scn:1:9: error: '-' without digits, expected a number");
  EXPECT_EQ(error_of("1e999"), "t.scn:1:1: error: bad number '1e999', expected a decimal number");
}

TEST(Lexer, UnexpectedCharacter) {
  EXPECT_EQ(error_of("cube A 1 1 1 ;\nset B add A {"),
            "t.scn:2:13: error: unexpected character '{', expected a name, a number, '(', ')', "
            "';' or '!'");
  EXPECT_EQ(error_of("cube \x01"),
            "t.scn:1:6: error: unexpected character byte 1, expected a name, a number, '(', "
            "')', ';' or '!'");
}

TEST(Lexer, ParseNumberRejectsWhatIsNotADecimalLiteral) {
  double v = 0;
  EXPECT_TRUE(bv::parse_number("-10.84", v));
  EXPECT_EQ(v, -10.84);
  EXPECT_TRUE(bv::parse_number("+.5", v));
  EXPECT_EQ(v, 0.5);
  for (const char* bad : {"", "+", "-", "inf", "nan", "-inf", "1,5", "0x10", "++1", "1 ", "e5"})
    EXPECT_FALSE(bv::parse_number(bad, v)) << bad;
}
