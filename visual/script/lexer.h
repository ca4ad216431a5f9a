#pragma once
// Scene-script text -> tokens.  The lexer knows no keywords: a keyword is a Word the
// parser recognises (case-insensitively).  What it does know:
//   - '!' starts a comment to the end of the line; all other white space separates;
//   - a Word starts with a letter or '_' and continues with letters, digits and
//     "_#.+-", so names such as IRB1600_X-120_m2004_rev0_01-1_Body0, body references
//     such as Impact_Pendulum#1 and glued axis values such as x173.648 or y-500 are
//     single Words (the parser splits the last two);
//   - a Number starts with a digit, or with '+', '-' or '.' followed by a digit or
//     '.', and must be a complete decimal floating-point literal ("4.16.0" and "12ab"
//     are errors, not two tokens);
//   - '(' ')' ';' are tokens of their own, so "Impact_Pendulum#1(shift" is three.

#include <string>
#include <string_view>
#include <vector>

#include "diagnostics/source_error.h"

namespace bondsim::visual {

enum class TokenKind { Word, Number, LParen, RParen, Semicolon, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;     // as written ("" for End)
  double number = 0.0;  // value of a Number
  SourceLoc loc;
};

// Throws SourceError on an invalid character or a malformed number.
std::vector<Token> tokenize(std::string_view text, const std::string& file);

// Parses a complete decimal floating-point literal with an optional sign, ignoring
// the locale; false if `text` is anything else (also used for glued axis values).
bool parse_number(std::string_view text, double& value);

// How a token is named in messages: 'cube', end of file, ';'.
std::string describe(const Token& token);

}  // namespace bondsim::visual
