#include "bondsim/lang/lexer.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>

#include "diagnostics/source_error.h"

namespace bondsim::lang {

const char* tok_name(Tok t) {
  switch (t) {
    case Tok::End: return "end of file";
    case Tok::Ident: return "identifier";
    case Tok::Number: return "number";
    case Tok::String: return "string";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Comma: return "','";
    case Tok::Semicolon: return "';'";
    case Tok::Colon: return "':'";
    case Tok::Dot: return "'.'";
    case Tok::Assign: return "'='";
    case Tok::Eq: return "'=='";
    case Tok::Ne: return "'!='";
    case Tok::Lt: return "'<'";
    case Tok::Le: return "'<='";
    case Tok::Gt: return "'>'";
    case Tok::Ge: return "'>='";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Quote: return "'''";
    case Tok::Arrow: return "'->'";
    case Tok::BackArrow: return "'<-'";
  }
  return "?";
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::End: return "end of file";
    case Tok::Ident: return "'" + t.text + "'";
    case Tok::Number: return "number " + t.text;
    case Tok::String: return "string \"" + t.text + "\"";
    default: return tok_name(t.kind);
  }
}

namespace {

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.loc = here();
      if (i_ >= s_.size()) {
        t.kind = Tok::End;
        out.push_back(std::move(t));
        return out;
      }
      const char c = s_[i_];
      if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        const std::size_t b = i_;
        while (i_ < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
          advance();
        t.kind = Tok::Ident;
        t.text = std::string(s_.substr(b, i_ - b));
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i_ + 1 < s_.size() &&
                  std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))) {
        lex_number(t);
      } else if (c == '"') {
        lex_string(t);
      } else {
        lex_punct(t);
      }
      t.end = here();
      out.push_back(std::move(t));
    }
  }

 private:
  SourceLoc here() const { return {file_, line_, col_}; }

  [[noreturn]] void fail(const SourceLoc& at, const std::string& msg) const {
    throw SourceError(at, msg);
  }

  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }

  bool at(char c, std::size_t k = 0) const { return i_ + k < s_.size() && s_[i_ + k] == c; }

  void skip_space_and_comments() {
    for (;;) {
      while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) advance();
      if (at('/') && at('/', 1)) {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
      } else if (at('/') && at('*', 1)) {
        const SourceLoc start = here();
        advance();
        advance();
        while (i_ < s_.size() && !(at('*') && at('/', 1))) advance();
        if (i_ >= s_.size()) fail(start, "found an unterminated comment '/*', expected '*/'");
        advance();
        advance();
      } else {
        return;
      }
    }
  }

  void lex_number(Token& t) {
    const std::size_t b = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) advance();
    if (at('.')) {
      advance();
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) advance();
    }
    if (at('e') || at('E')) {
      const std::size_t k = (at('+', 1) || at('-', 1)) ? 2 : 1;
      if (i_ + k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_ + k]))) {
        for (std::size_t j = 0; j < k; ++j) advance();
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) advance();
      } else {
        fail(t.loc, "found '" + std::string(s_.substr(b, i_ - b + k)) +
                        "', expected digits of an exponent after the 'e'");
      }
    }
    t.kind = Tok::Number;
    t.text = std::string(s_.substr(b, i_ - b));
    errno = 0;
    t.number = std::strtod(t.text.c_str(), nullptr);
    if (errno == ERANGE) fail(t.loc, "found number " + t.text + " out of range, expected a finite number");
    if (i_ < s_.size() && (std::isalpha(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      fail(here(), "found '" + std::string(1, s_[i_]) + "' right after number " + t.text +
                       ", expected an operator or a space");
  }

  void lex_string(Token& t) {
    advance();  // opening quote
    std::string v;
    for (;;) {
      if (i_ >= s_.size() || s_[i_] == '\n')
        fail(t.loc, "found an unterminated string, expected a closing '\"' on the same line");
      const char c = s_[i_];
      if (c == '"') {
        advance();
        break;
      }
      if (c == '\\') {
        const SourceLoc esc = here();
        advance();
        if (i_ >= s_.size()) fail(esc, "found '\\' at end of file, expected an escape");
        const char n = s_[i_];
        if (n == 'n') v += '\n';
        else if (n == 't') v += '\t';
        else if (n == '"' || n == '\\') v += n;
        else fail(esc, std::string("found escape '\\") + n + "', expected \\n, \\t, \\\" or \\\\");
        advance();
        continue;
      }
      v += c;
      advance();
    }
    t.kind = Tok::String;
    t.text = std::move(v);
  }

  void lex_punct(Token& t) {
    const char c = s_[i_];
    auto one = [&](Tok k) {
      t.kind = k;
      t.text = std::string(1, c);
      advance();
    };
    auto two = [&](Tok k) {
      t.kind = k;
      t.text = std::string(s_.substr(i_, 2));
      advance();
      advance();
    };
    switch (c) {
      case '(': return one(Tok::LParen);
      case ')': return one(Tok::RParen);
      case '[': return one(Tok::LBracket);
      case ']': return one(Tok::RBracket);
      case '{': return one(Tok::LBrace);
      case '}': return one(Tok::RBrace);
      case ',': return one(Tok::Comma);
      case ';': return one(Tok::Semicolon);
      case ':': return one(Tok::Colon);
      case '.': return one(Tok::Dot);
      case '+': return one(Tok::Plus);
      case '*': return one(Tok::Star);
      case '/': return one(Tok::Slash);
      case '^': return one(Tok::Caret);
      case '\'': return one(Tok::Quote);
      case '=': return at('=', 1) ? two(Tok::Eq) : one(Tok::Assign);
      case '!':
        if (at('=', 1)) return two(Tok::Ne);
        break;
      case '<':
        if (at('=', 1)) return two(Tok::Le);
        if (at('-', 1)) return two(Tok::BackArrow);
        return one(Tok::Lt);
      case '>': return at('=', 1) ? two(Tok::Ge) : one(Tok::Gt);
      case '-': return at('>', 1) ? two(Tok::Arrow) : one(Tok::Minus);
      default: break;
    }
    std::string shown = std::isprint(static_cast<unsigned char>(c))
                            ? "'" + std::string(1, c) + "'"
                            : "byte " + std::to_string(static_cast<unsigned char>(c));
    fail(t.loc, "found " + shown + ", expected a name, a number, a string or an operator");
  }

  std::string_view s_;
  std::string file_;
  std::size_t i_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  return Lexer(text, file).run();
}

}  // namespace bondsim::lang
