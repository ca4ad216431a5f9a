#include "visual/script/token_cursor.h"

#include <array>
#include <cmath>

#include "visual/script/keywords.h"

namespace bondsim::visual {

int axis_letter(std::string_view word) {
  if (word.size() != 1) return -1;
  const char c = word[0];
  if (c == 'x' || c == 'X') return 0;
  if (c == 'y' || c == 'Y') return 1;
  if (c == 'z' || c == 'Z') return 2;
  return -1;
}

namespace {

// An axis letter with its value glued on: "x173.648", "y-500", "Z+.5".
bool looks_glued_axis(std::string_view word) {
  if (word.size() < 2 || axis_letter(word.substr(0, 1)) < 0) return false;
  const char c = word[1];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

}  // namespace

TokenCursor::TokenCursor(const std::vector<Token>& tokens) : tokens_(tokens) {
  if (tokens_.empty() || tokens_.back().kind != TokenKind::End)
    throw std::invalid_argument("TokenCursor: the token list must end with an End token");
}

const Token& TokenCursor::peek(std::size_t ahead) const {
  const std::size_t i = pos_ + ahead;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}
const Token& TokenCursor::next() {
  const Token& t = peek();
  if (pos_ < tokens_.size() - 1) ++pos_;
  return t;
}
bool TokenCursor::at_word(std::string_view lower_keyword) const {
  return peek().kind == TokenKind::Word && to_lower(peek().text) == lower_keyword;
}

void TokenCursor::fail(const Token& found, const std::string& expected) const {
  throw SourceError(found.loc, describe(found) + ", expected " + expected);
}

void TokenCursor::expect_end(const std::string& what, const SourceLoc& begun) {
  if (peek().kind != TokenKind::Semicolon)
    fail(peek(), "';' to end the " + what + " statement begun at " + format_line_column(begun));
  next();
}

double TokenCursor::number(const std::string& what) {
  if (peek().kind != TokenKind::Number) fail(peek(), what);
  return next().number;
}
double TokenCursor::positive(const std::string& what) {
  const Token& t = peek();
  const double v = number("a positive number (" + what + ")");
  if (!(v > 0.0)) fail(t, "a positive number (" + what + ")");
  return v;
}
double TokenCursor::non_negative(const std::string& what) {
  const Token& t = peek();
  const double v = number("a number >= 0 (" + what + ")");
  if (v < 0.0) fail(t, "a number >= 0 (" + what + ")");
  return v;
}
int TokenCursor::integer(const std::string& what, int min, int max) {
  const Token& t = peek();
  const double v = number(what);
  if (v != std::floor(v) || v < min || v > max) fail(t, what);
  return static_cast<int>(v);
}

// A name being declared: a Word that is not a statement keyword and has no '#'.
std::string TokenCursor::declared_name(const std::string& what) {
  const Token& t = peek();
  if (t.kind != TokenKind::Word) fail(t, what);
  if (is_statement_keyword(t.text))
    throw SourceError(t.loc, "keyword '" + t.text + "', expected " + what);
  if (t.text.find('#') != std::string::npos)
    throw SourceError(t.loc, "'" + t.text + "', expected " + what +
                                 " without '#' ('#k' names body k of the system)");
  return next().text;
}

ast::NameRef TokenCursor::name_ref(const std::string& what) {
  const Token& t = peek();
  if (t.kind != TokenKind::Word) fail(t, what);
  if (is_statement_keyword(t.text))
    throw SourceError(t.loc, "keyword '" + t.text + "', expected " + what);
  next();
  ast::NameRef ref;
  ref.text = t.text;
  ref.loc = t.loc;
  const std::size_t hash = t.text.find('#');
  ref.name = t.text.substr(0, hash);
  if (hash != std::string::npos) {
    const std::string index = t.text.substr(hash + 1);
    const bool digits = !index.empty() && index.size() <= 6 &&
                        index.find_first_not_of("0123456789") == std::string::npos;
    if (!digits)
      throw SourceError(t.loc, "bad body index '" + index + "' in '" + t.text +
                                   "', expected a whole number after '#'");
    ref.body_index = std::stoi(index);
  }
  return ref;
}

// "( shift x a y b z c euler p q r ... )"
ast::Transform TokenCursor::transform() {
  const Token& open = next();  // '(' checked by the caller
  ast::Transform tr;
  tr.loc = open.loc;
  const std::string close = "'shift', 'euler' or ')' to close the transform opened at " +
                            format_line_column(open.loc);
  for (;;) {
    const Token& t = peek();
    if (t.kind == TokenKind::RParen) {
      next();
      return tr;
    }
    if (t.kind != TokenKind::Word) fail(t, close);
    const std::string kw = to_lower(t.text);
    ast::TransformStep step;
    step.loc = t.loc;
    if (kw == "shift") {
      next();
      step.kind = ast::TransformStep::Kind::Shift;
      shift_values(step.values);
    } else if (kw == "euler") {
      next();
      step.kind = ast::TransformStep::Kind::Euler;
      for (int i = 0; i < 3; ++i)
        step.values[i] = number("three Euler angles (ZYZ, degrees) after 'euler'");
    } else {
      fail(t, close);
    }
    tr.steps.push_back(step);
  }
}

void TokenCursor::shift_values(Eigen::Vector3d& values) {
  std::array<bool, 3> seen{false, false, false};
  int count = 0;
  while (peek().kind == TokenKind::Word &&
         (axis_letter(peek().text) >= 0 || looks_glued_axis(peek().text))) {
    const Token& t = next();
    const int axis = axis_letter(t.text.substr(0, 1));
    double v = 0.0;
    if (t.text.size() == 1) {
      v = number("a distance (mm) after '" + t.text + "'");
    } else if (!parse_number(std::string_view(t.text).substr(1), v)) {
      throw SourceError(t.loc, "bad number '" + t.text.substr(1) + "' in '" + t.text +
                                   "', expected an axis letter and a decimal number");
    }
    if (seen[static_cast<std::size_t>(axis)])
      throw SourceError(t.loc, "axis '" + t.text.substr(0, 1) +
                                   "' given twice in one shift, expected each of x, y, z "
                                   "at most once");
    seen[static_cast<std::size_t>(axis)] = true;
    values[axis] = v;
    ++count;
  }
  if (count == 0) fail(peek(), "an axis x, y or z and a distance after 'shift'");
}

ast::Transform TokenCursor::optional_transform() {
  if (peek().kind == TokenKind::LParen) return transform();
  return {};
}

// "( v v v ... )" after initial / maximum.
std::vector<ast::Number> TokenCursor::value_list(const std::string& keyword) {
  if (peek().kind != TokenKind::LParen) fail(peek(), "'(' after '" + keyword + "'");
  next();
  std::vector<ast::Number> values;
  while (peek().kind == TokenKind::Number) {
    const Token& t = next();
    values.push_back({t.number, t.loc});
  }
  if (peek().kind != TokenKind::RParen) fail(peek(), "a number or ')' in the " + keyword + " list");
  next();
  return values;
}


void TokenCursor::options(std::vector<Option>& opts, const std::string& what,
                          const SourceLoc& begun) {
  std::string keys;
  for (std::size_t i = 0; i < opts.size(); ++i)
    keys += std::string(i ? ", " : "") + "'" + opts[i].key + "'";
  for (;;) {
    const Token& t = peek();
    if (t.kind == TokenKind::Semicolon) break;
    Option* hit = nullptr;
    if (t.kind == TokenKind::Word)
      for (auto& o : opts)
        if (to_lower(t.text) == o.key) hit = &o;
    if (!hit)
      fail(t, keys + " or ';' to end the " + what + " statement begun at " + format_line_column(begun));
    if (hit->seen)
      throw SourceError(t.loc, "'" + t.text + "' given twice, expected each of " + keys +
                                   " at most once");
    next();
    hit->read();
    hit->seen = true;
  }
  for (const auto& o : opts)
    if (o.required && !o.seen)
      fail(peek(), std::string("'") + o.key + "' before the end of the " + what +
                       " statement begun at " + format_line_column(begun));
}

}  // namespace bondsim::visual
