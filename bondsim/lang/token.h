#pragma once
// Tokens of the modelling language.  Keywords are not reserved at the lexical level:
// statement words (parameter, bond, ...) are recognised by the parser only where a
// statement starts, so `I`, `C`, `R` or `state` stay usable as names elsewhere.  Only
// `and`, `or`, `not` are operators inside expressions.

#include <string>

#include "diagnostics/source_error.h"

namespace bondsim::lang {

enum class Tok {
  End,
  Ident,
  Number,
  String,
  LParen, RParen, LBracket, RBracket, LBrace, RBrace,
  Comma, Semicolon, Colon, Dot,
  Assign,                 // =
  Eq, Ne, Lt, Le, Gt, Ge, // == != < <= > >=
  Plus, Minus, Star, Slash, Caret,
  Quote,                  // ' (postfix transpose)
  Arrow,                  // ->  (power direction of a bond)
  BackArrow,              // <-
};

const char* tok_name(Tok t);

struct Token {
  Tok kind = Tok::End;
  std::string text;       // identifier, the literal's spelling, or the string's value
  double number = 0.0;
  SourceLoc loc;
  SourceLoc end;          // just past its last character (where a missing ';' belongs)
};

// How a token is shown in "found X" diagnostics.
std::string describe(const Token& t);

}  // namespace bondsim::lang
