#include "visual/script/lexer.h"

#include <charconv>
#include <cmath>

namespace bondsim::visual {

namespace {

bool is_word_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_word_char(char c) {
  return is_word_start(c) || is_digit(c) || c == '#' || c == '.' || c == '+' || c == '-';
}

// Walks the text keeping line and column; columns are 1-based byte offsets.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& file) : text_(text), file_(file) {}
  bool done() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  SourceLoc loc() const { return {file_, line_, column_}; }
  std::size_t pos() const { return pos_; }
  std::string_view slice(std::size_t from) const { return text_.substr(from, pos_ - from); }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

bool starts_number(const Cursor& c) {
  const char a = c.peek();
  if (is_digit(a)) return true;
  if (a == '.') return is_digit(c.peek(1));
  if (a == '+' || a == '-') return is_digit(c.peek(1)) || c.peek(1) == '.';
  return false;
}

}  // namespace

bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return false;
  // from_chars also accepts "inf" and "nan"; a script number must start like one.
  const std::size_t digits_at = text.front() == '-' ? 1 : 0;
  if (digits_at >= text.size()) return false;
  const char first = text[digits_at];
  if (!is_digit(first) && first != '.') return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::End: return "end of file";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Semicolon: return "';'";
    case TokenKind::Word:
    case TokenKind::Number: break;
  }
  return "'" + token.text + "'";
}

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  std::vector<Token> tokens;
  Cursor c(text, file);
  while (!c.done()) {
    const char ch = c.peek();
    if (ch == '!') {
      while (!c.done() && c.peek() != '\n') c.advance();
      continue;
    }
    if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v') {
      c.advance();
      continue;
    }
    Token t;
    t.loc = c.loc();
    const std::size_t from = c.pos();
    if (ch == '(' || ch == ')' || ch == ';') {
      t.kind = ch == '(' ? TokenKind::LParen : ch == ')' ? TokenKind::RParen : TokenKind::Semicolon;
      c.advance();
      t.text = std::string(c.slice(from));
    } else if (is_word_start(ch)) {
      while (!c.done() && is_word_char(c.peek())) c.advance();
      t.kind = TokenKind::Word;
      t.text = std::string(c.slice(from));
    } else if (starts_number(c)) {
      while (!c.done() && is_word_char(c.peek())) c.advance();
      t.kind = TokenKind::Number;
      t.text = std::string(c.slice(from));
      if (!parse_number(t.text, t.number))
        throw SourceError(t.loc, "bad number '" + t.text + "', expected a decimal number");
    } else if (ch == '+' || ch == '-' || ch == '.') {
      throw SourceError(t.loc, std::string("'") + ch + "' without digits, expected a number");
    } else {
      const auto code = static_cast<unsigned>(static_cast<unsigned char>(ch));
      std::string shown = code >= 0x20 && code < 0x7f ? std::string("'") + ch + "'"
                                                       : "byte " + std::to_string(code);
      throw SourceError(t.loc, "unexpected character " + shown +
                                   ", expected a name, a number, '(', ')', ';' or '!'");
    }
    tokens.push_back(std::move(t));
  }
  Token end;
  end.kind = TokenKind::End;
  end.loc = c.loc();
  tokens.push_back(std::move(end));
  return tokens;
}

}  // namespace bondsim::visual
