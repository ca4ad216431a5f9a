#pragma once
// The parser's view of the token list: reading tokens in order, and the pieces every
// statement is made of (numbers with their allowed range, names, body references,
// transforms, value lists, keyword options).  Each reader either returns what it read
// or throws SourceError at the offending token: "<found>, expected <what>".

#include <Eigen/Core>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "visual/script/ast.h"
#include "visual/script/lexer.h"

namespace bondsim::visual {

// 0, 1, 2 for a lone axis letter x, y, z (either case), -1 otherwise.
int axis_letter(std::string_view word);

class TokenCursor {
 public:
  // `tokens` must end with an End token (tokenize() guarantees it) and outlive this.
  explicit TokenCursor(const std::vector<Token>& tokens);

  const Token& peek(std::size_t ahead = 0) const;  // End once past the end
  const Token& next();                             // returns the token it passes
  bool at_word(std::string_view lower_keyword) const;

  [[noreturn]] void fail(const Token& found, const std::string& expected) const;
  // ';' or an "unterminated statement" error naming where the statement began.
  void expect_end(const std::string& what, const SourceLoc& begun);

  double number(const std::string& what);
  double positive(const std::string& what);
  double non_negative(const std::string& what);
  int integer(const std::string& what, int min, int max);

  // A name being declared: a Word that is not a statement keyword and has no '#'.
  std::string declared_name(const std::string& what);
  // A name being used, possibly a body "NAME#k".
  ast::NameRef name_ref(const std::string& what);

  // "( shift x a y b z c euler p q r ... )"; the caller has seen the '('.
  ast::Transform transform();
  // A transform if the next token is '(', else the identity.
  ast::Transform optional_transform();
  // "( v v v ... )" after `keyword` (initial, maximum, polygon, vertices).
  std::vector<ast::Number> value_list(const std::string& keyword);

  // Keyword-value options in any order, each at most once, until ';' (not consumed).
  struct Option {
    const char* key;  // lower case
    bool required;
    std::function<void()> read;  // reads the value after the key
    bool seen = false;
  };
  void options(std::vector<Option>& opts, const std::string& what, const SourceLoc& begun);

 private:
  void shift_values(Eigen::Vector3d& values);

  const std::vector<Token>& tokens_;
  std::size_t pos_ = 0;
};

}  // namespace bondsim::visual
