#include "bondsim/lang/parser.h"

#include <array>

#include "diagnostics/source_error.h"
#include "bondsim/lang/lexer.h"

namespace bondsim::lang {

const char* binop_text(BinOp op) {
  switch (op) {
    case BinOp::Add: return "+";
    case BinOp::Sub: return "-";
    case BinOp::Mul: return "*";
    case BinOp::Div: return "/";
    case BinOp::Pow: return "^";
    case BinOp::Lt: return "<";
    case BinOp::Le: return "<=";
    case BinOp::Gt: return ">";
    case BinOp::Ge: return ">=";
    case BinOp::Eq: return "==";
    case BinOp::Ne: return "!=";
    case BinOp::And: return "and";
    case BinOp::Or: return "or";
  }
  return "?";
}

std::string BondEnd::text() const {
  std::string s;
  for (const auto& p : path) {
    if (!s.empty()) s += '.';
    s += p;
  }
  return s;
}

namespace {

constexpr std::array<std::string_view, 21> kStatementWords = {
    "parameter", "port", "input", "signal", "hold", "variable", "state", "equation", "output",
    "bond", "annotate", "ipc", "run", "import", "component", "model", "discrete", "when", "initial", "for",
    "invariant"};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : toks_(tokenize(text, file)) {}

  FileAst file(const std::string& path) {
    FileAst f;
    f.path = path;
    while (!at(Tok::End)) {
      const Token& t = peek();
      if (is_word("import")) {
        f.imports.push_back(import_stmt());
      } else if (is_word("component") || is_word("model")) {
        f.components.push_back(component());
      } else {
        fail(t, "'import', 'component' or 'model'");
      }
    }
    return f;
  }

  ExprPtr lone_expression() {
    ExprPtr e = expr();
    expect(Tok::End, "end of the expression");
    return e;
  }

 private:
  // --- token helpers ---------------------------------------------------------------
  const Token& peek(std::size_t k = 0) const {
    return toks_[std::min(pos_ + k, toks_.size() - 1)];
  }
  bool at(Tok k) const { return peek().kind == k; }
  bool is_word(std::string_view w, std::size_t k = 0) const {
    return peek(k).kind == Tok::Ident && peek(k).text == w;
  }
  const Token& next() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool accept(Tok k) {
    if (!at(k)) return false;
    next();
    return true;
  }
  [[noreturn]] void fail(const Token& t, const std::string& expected) const {
    throw SourceError(t.loc, "found " + describe(t) + ", expected " + expected);
  }
  const Token& expect(Tok k, const std::string& expected) {
    if (!at(k)) fail(peek(), expected);
    return next();
  }
  const Token& ident(const std::string& what) {
    if (!at(Tok::Ident)) fail(peek(), what);
    return next();
  }
  // A ';' missing at the end of a line is reported right after the token it should
  // follow, not at whatever comes next (often a line or more further down); something
  // else on the same line is reported where it stands.
  void semicolon() {
    if (at(Tok::Semicolon)) {
      next();
      return;
    }
    const Token& prev = toks_[pos_ > 0 ? pos_ - 1 : 0];
    const bool line_ended = pos_ > 0 && peek().loc.line != prev.end.line;
    throw SourceError(line_ended ? prev.end : peek().loc,
                      "found " + describe(peek()) + ", expected ';'" +
                          (pos_ > 0 ? " after " + describe(prev) : std::string()));
  }

  // --- files and components -----------------------------------------------------------
  Import import_stmt() {
    Import im;
    im.loc = next().loc;
    if (at(Tok::String)) {
      im.quoted = true;
      im.target = next().text;
    } else {
      im.target = ident("a library name or a quoted file path after 'import'").text;
    }
    semicolon();
    return im;
  }

  ComponentDef component() {
    ComponentDef c;
    const Token& kw = next();
    c.is_model = kw.text == "model";
    const Token& name = ident(std::string("a name after '") + kw.text + "'");
    if (is_statement_keyword(name.text))
      throw SourceError(name.loc, "found statement word '" + name.text + "' as a " +
                                          kw.text + " name, expected another name");
    c.name = name.text;
    c.loc = name.loc;
    expect(Tok::LBrace, "'{' to open the body of " + std::string(kw.text) + " " + c.name);
    while (!at(Tok::RBrace)) {
      if (at(Tok::End)) fail(peek(), "'}' to close " + std::string(kw.text) + " " + c.name);
      c.body.push_back(statement());
    }
    next();
    return c;
  }

  // --- statements --------------------------------------------------------------------------
  Stmt statement() {
    const Token& t = peek();
    if (t.kind == Tok::Number) return instance();
    if (t.kind != Tok::Ident) fail(t, "a statement (a declaration, 'bond', 'equation', ...)");
    const std::string& w = t.text;
    if (w == "parameter") return parameter();
    if (w == "port") return port();
    if (w == "input") return input();
    if (w == "signal") return named_value(StmtKind::Signal);
    if (w == "output") return named_value(StmtKind::Output);
    if (w == "hold") return hold();
    if (w == "variable") return variable(StmtKind::Variable);
    if (w == "state") return variable(StmtKind::State);
    if (w == "equation") return equation();
    if (w == "bond") return bond();
    if (w == "annotate") return annotate();
    if (w == "ipc") return ipc();
    if (w == "run") return run();
    if (w == "discrete") return discrete();
    if (w == "when") return when();
    if (w == "initial") return initial();
    if (w == "for") return for_loop();
    if (w == "invariant") return invariant();
    if (w == "import" || w == "component" || w == "model")
      fail(t, "a statement; '" + w + "' is only allowed at the top level of a file");
    return instance();
  }

  Stmt begin(StmtKind k) {
    Stmt s;
    s.kind = k;
    s.loc = next().loc;
    return s;
  }

  void declared_name(Stmt& s, const std::string& what) {
    const Token& n = ident(what);
    s.name = n.text;
    s.name_loc = n.loc;
  }

  void optional_shape(Stmt& s) {
    if (!accept(Tok::LBracket)) return;
    s.shape.push_back(expr());
    if (accept(Tok::Comma)) s.shape.push_back(expr());
    expect(Tok::RBracket, "']' to close the dimension");
  }

  Stmt parameter() {
    Stmt s = begin(StmtKind::Parameter);
    declared_name(s, "a parameter name");
    expect(Tok::Assign, "'=' and the parameter's default value");
    s.value = expr();
    semicolon();
    return s;
  }

  Stmt port() {
    Stmt s = begin(StmtKind::Port);
    declared_name(s, "a port name");
    optional_shape(s);
    if (is_word("in")) {
      next();
    } else if (is_word("out")) {
      next();
      s.port_out = true;
    }
    if (at(Tok::String)) s.unit = next().text;  // the port's domain, e.g. "rotation"
    if (s.shape.size() > 1)
      throw SourceError(s.name_loc, "found a matrix shape for port " + s.name +
                                            ", expected one dimension [n]");
    semicolon();
    return s;
  }

  Stmt input() {
    Stmt s = begin(StmtKind::Input);
    declared_name(s, "an input name");
    optional_shape(s);
    if (accept(Tok::Assign)) s.value = expr();
    semicolon();
    return s;
  }

  Stmt hold() {
    Stmt s = begin(StmtKind::Hold);
    declared_name(s, "a held value's name");
    optional_shape(s);
    expect(Tok::Assign, "'=' and the expression to hold");
    s.value = expr();
    semicolon();
    return s;
  }

  // for NAME in LO:HI { bonds and equations }
  Stmt for_loop() {
    Stmt s = begin(StmtKind::For);
    declared_name(s, "a loop variable after 'for'");
    if (!is_word("in")) fail(peek(), "'in' and a range LO:HI");
    next();
    s.lhs = expr();
    expect(Tok::Colon, "':' in the range LO:HI");
    s.value = expr();
    expect(Tok::LBrace, "'{' to open the body of 'for'");
    while (!accept(Tok::RBrace)) {
      if (at(Tok::End)) fail(peek(), "'}' to close 'for'");
      if (!is_word("bond") && !is_word("equation") && !is_word("for"))
        fail(peek(), "'bond', 'equation' or 'for' in the body of 'for'");
      s.body.push_back(statement());
      if (s.body.back().kind == StmtKind::Bond && !s.body.back().name.empty())
        throw SourceError(s.body.back().name_loc, "found named bond " + s.body.back().name +
                                                      " in a loop, expected names only outside 'for' (one name, one bond)");
    }
    accept(Tok::Semicolon);
    return s;
  }

  // initial equation LHS = RHS;  or  initial steady;
  Stmt initial() {
    const Token& kw = next();
    Stmt s;
    s.loc = kw.loc;
    if (is_word("steady")) {
      next();
      s.kind = StmtKind::Steady;
      semicolon();
      return s;
    }
    if (!is_word("equation")) fail(peek(), "'equation' or 'steady' after 'initial'");
    next();
    s.kind = StmtKind::InitialEquation;
    s.lhs = expr();
    expect(Tok::Assign, "'=' between the two sides of the equation");
    s.value = expr();
    semicolon();
    return s;
  }

  Stmt discrete() {
    Stmt s = begin(StmtKind::Discrete);
    declared_name(s, "a discrete variable's name");
    optional_shape(s);
    expect(Tok::Assign, "'=' and the discrete variable's initial value");
    s.value = expr();
    semicolon();
    return s;
  }

  // when RELATION { reinit(x, expr); d = expr; ... }
  Stmt when() {
    Stmt s = begin(StmtKind::When);
    s.value = expr();
    expect(Tok::LBrace, "'{' to open the actions of 'when'");
    while (!accept(Tok::RBrace)) {
      Stmt a;
      a.loc = peek().loc;
      if (is_word("reinit") && peek(1).kind == Tok::LParen) {
        a.kind = StmtKind::Reinit;
        next();
        next();
        a.lhs = expr();
        expect(Tok::Comma, "',' and the new value in reinit(state, value)");
        a.value = expr();
        expect(Tok::RParen, "')' to close reinit(state, value)");
      } else if (at(Tok::Ident) && peek(1).kind == Tok::Assign) {
        a.kind = StmtKind::Assign;
        declared_name(a, "a discrete variable");
        next();
        a.value = expr();
      } else {
        fail(peek(), "an action ('reinit(state, value);' or 'discrete = value;') or '}'");
      }
      semicolon();
      s.body.push_back(std::move(a));
    }
    accept(Tok::Semicolon);  // a block needs no ';' after its '}'
    return s;
  }

  Stmt named_value(StmtKind k) {
    Stmt s = begin(k);
    declared_name(s, k == StmtKind::Output ? "a result column name" : "a signal name");
    expect(Tok::Assign, "'=' and an expression");
    s.value = expr();
    semicolon();
    return s;
  }

  Stmt variable(StmtKind k) {
    Stmt s = begin(k);
    declared_name(s, "a variable name");
    optional_shape(s);
    if (k == StmtKind::State) {
      expect(Tok::Assign, "'=' and the state's initial value");
      s.value = expr();
    } else if (accept(Tok::Assign)) {
      s.value = expr();
    }
    if (at(Tok::String)) s.unit = next().text;
    semicolon();
    return s;
  }

  Stmt equation() {
    Stmt s = begin(StmtKind::Equation);
    s.lhs = expr();
    expect(Tok::Assign, "'=' between the two sides of the equation");
    s.value = expr();
    semicolon();
    return s;
  }

  // invariant LHS = RHS [given X, Y ...];  (the model's equations keep it; the solver
  // projects the states onto it, moving every state but the given ones)
  Stmt invariant() {
    Stmt s = begin(StmtKind::Invariant);
    s.lhs = expr();
    expect(Tok::Assign, "'=' between the two sides of the invariant");
    s.value = expr();
    if (is_word("given")) {
      next();
      do {
        Arg a;
        a.loc = peek().loc;
        a.value = expr();
        s.args.push_back(std::move(a));
      } while (accept(Tok::Comma));
    }
    semicolon();
    return s;
  }

  BondEnd bond_end() {
    BondEnd e;
    const Token& first = ident("a bond end (an element, junction or port name)");
    e.loc = first.loc;
    e.path.push_back(first.text);
    if (accept(Tok::LBracket)) {  // an element of an array of components
      e.index = expr();
      expect(Tok::RBracket, "']' to close the array index");
    }
    while (accept(Tok::Dot)) e.path.push_back(ident("a port name after '.'").text);
    return e;
  }

  Stmt bond() {
    Stmt s = begin(StmtKind::Bond);
    if (at(Tok::Ident) && peek(1).kind == Tok::Colon) {  // a named bond: `bond NAME: a -> b;`
      declared_name(s, "a bond name");
      next();
    }
    s.chain.push_back(bond_end());
    do {
      if (!at(Tok::Arrow) && !at(Tok::BackArrow)) fail(peek(), "'->' or '<-' (the power direction)");
      s.arrow_locs.push_back(peek().loc);
      s.forward.push_back(next().kind == Tok::Arrow);
      s.chain.push_back(bond_end());
    } while (at(Tok::Arrow) || at(Tok::BackArrow));
    if (!s.name.empty() && s.chain.size() > 2)
      throw SourceError(s.arrow_locs[1], "found a second arrow in named bond " + s.name +
                                             ", expected one bond (a name names one bond)");
    semicolon();
    return s;
  }

  std::vector<Arg> arg_list(bool allow_positional) {
    std::vector<Arg> args;
    expect(Tok::LParen, "'('");
    if (accept(Tok::RParen)) return args;
    do {
      Arg a;
      a.loc = peek().loc;
      if (at(Tok::Ident) && peek(1).kind == Tok::Assign) {
        a.name = next().text;
        next();
      } else if (!allow_positional || !args.empty()) {
        fail(peek(), "a named argument 'name = value'");
      }
      a.value = expr();
      args.push_back(std::move(a));
    } while (accept(Tok::Comma));
    expect(Tok::RParen, "',' or ')'");
    return args;
  }

  Stmt annotate() {
    Stmt s = begin(StmtKind::Annotate);
    declared_name(s, "an annotation kind (e.g. rigid_body)");
    s.args = arg_list(false);
    semicolon();
    return s;
  }

  Stmt run() {
    Stmt s = begin(StmtKind::Run);
    s.args = arg_list(false);
    semicolon();
    return s;
  }

  Stmt ipc() {
    Stmt s = begin(StmtKind::Ipc);
    if (at(Tok::Ident)) declared_name(s, "a name");
    if (at(Tok::LParen)) s.args = arg_list(false);
    expect(Tok::LBrace, "'{' to open the ipc block");
    while (!accept(Tok::RBrace)) {
      if (is_word("send")) {
        next();
        Arg a;
        a.loc = peek().loc;
        a.name = ident("the name of a sent signal").text;
        expect(Tok::Assign, "'=' and the sent value");
        a.value = expr();
        s.sends.push_back(std::move(a));
      } else if (is_word("receive") && is_word("contact", 1) && peek(2).kind == Tok::Ident) {
        next();
        next();
        Arg a;
        a.loc = peek().loc;
        a.name = ident("the name of a contact pair").text;
        s.contacts.push_back(std::move(a));
      } else if (is_word("receive")) {
        next();
        Arg a;
        a.loc = peek().loc;
        a.name = ident("the name of a received signal").text;
        if (accept(Tok::Assign)) a.value = expr();
        s.receives.push_back(std::move(a));
      } else {
        fail(peek(), "'send', 'receive' or '}'");
      }
      semicolon();
    }
    accept(Tok::Semicolon);  // a block needs no ';' after its '}'
    return s;
  }

  Stmt instance() {
    Stmt s;
    s.kind = StmtKind::Instance;
    const Token& type = next();
    s.loc = type.loc;
    s.type_loc = type.loc;
    if (type.kind == Tok::Number) {
      if (type.text != "0" && type.text != "1")
        fail(type, "a statement; a junction is declared with '0 name;' or '1 name;'");
      s.type = type.text;
    } else {
      s.type = type.text;
    }
    if (!at(Tok::Ident))
      fail(peek(), "a name for the " + (s.type == "0" || s.type == "1"
                                            ? s.type + "-junction"
                                            : "'" + s.type + "' instance"));
    declared_name(s, "a name");
    optional_shape(s);
    if (s.shape.size() > 1)
      throw SourceError(s.name_loc, "found a matrix shape for " + s.name +
                                            ", expected one bond dimension [n]");
    if (at(Tok::LParen)) s.args = arg_list(true);
    semicolon();
    return s;
  }

  // --- expressions ---------------------------------------------------------------------------
  static ExprPtr make(ExprKind k, const SourceLoc& loc) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->loc = loc;
    return e;
  }
  static ExprPtr binary(BinOp op, const SourceLoc& loc, ExprPtr a, ExprPtr b) {
    auto e = make(ExprKind::Binary, loc);
    e->bin = op;
    e->args.push_back(std::move(a));
    e->args.push_back(std::move(b));
    return e;
  }
  static ExprPtr unary(UnOp op, const SourceLoc& loc, ExprPtr a) {
    auto e = make(ExprKind::Unary, loc);
    e->un = op;
    e->args.push_back(std::move(a));
    return e;
  }

  ExprPtr expr() { return or_expr(); }

  ExprPtr or_expr() {
    ExprPtr a = and_expr();
    while (is_word("or")) {
      const SourceLoc loc = next().loc;
      a = binary(BinOp::Or, loc, std::move(a), and_expr());
    }
    return a;
  }

  ExprPtr and_expr() {
    ExprPtr a = not_expr();
    while (is_word("and")) {
      const SourceLoc loc = next().loc;
      a = binary(BinOp::And, loc, std::move(a), not_expr());
    }
    return a;
  }

  ExprPtr not_expr() {
    if (is_word("not")) {
      const SourceLoc loc = next().loc;
      return unary(UnOp::Not, loc, not_expr());
    }
    return relation();
  }

  ExprPtr relation() {
    ExprPtr a = additive(nullptr);
    BinOp op;
    switch (peek().kind) {
      case Tok::Lt: op = BinOp::Lt; break;
      case Tok::Le: op = BinOp::Le; break;
      case Tok::Gt: op = BinOp::Gt; break;
      case Tok::Ge: op = BinOp::Ge; break;
      case Tok::Eq: op = BinOp::Eq; break;
      case Tok::Ne: op = BinOp::Ne; break;
      case Tok::BackArrow: {
        // `a<-b` lexes as an arrow; in an expression it is `a < -b`.
        const Token& t = next();
        SourceLoc minus = t.loc;
        ++minus.column;
        ExprPtr neg = unary(UnOp::Neg, minus, unary_expr());
        return binary(BinOp::Lt, t.loc, std::move(a), additive(std::move(neg)));
      }
      default: return a;
    }
    const SourceLoc loc = next().loc;
    ExprPtr b = additive(nullptr);
    if (peek().kind == Tok::Lt || peek().kind == Tok::Le || peek().kind == Tok::Gt ||
        peek().kind == Tok::Ge || peek().kind == Tok::Eq || peek().kind == Tok::Ne)
      fail(peek(), "no second comparison; combine comparisons with 'and'");
    return binary(op, loc, std::move(a), std::move(b));
  }

  // `first`, when given, is an already parsed first unary operand.
  ExprPtr additive(ExprPtr first) {
    ExprPtr a = multiplicative(std::move(first));
    for (;;) {
      if (at(Tok::Plus) || at(Tok::Minus)) {
        const Token& t = next();
        const BinOp op = t.kind == Tok::Plus ? BinOp::Add : BinOp::Sub;
        a = binary(op, t.loc, std::move(a), multiplicative(nullptr));
      } else {
        return a;
      }
    }
  }

  ExprPtr multiplicative(ExprPtr first) {
    ExprPtr a = first ? std::move(first) : unary_expr();
    for (;;) {
      if (at(Tok::Star) || at(Tok::Slash)) {
        const Token& t = next();
        const BinOp op = t.kind == Tok::Star ? BinOp::Mul : BinOp::Div;
        a = binary(op, t.loc, std::move(a), unary_expr());
      } else {
        return a;
      }
    }
  }

  ExprPtr unary_expr() {
    if (at(Tok::Minus)) {
      const SourceLoc loc = next().loc;
      return unary(UnOp::Neg, loc, unary_expr());
    }
    if (at(Tok::Plus)) {
      next();
      return unary_expr();
    }
    return power();
  }

  ExprPtr power() {
    ExprPtr a = postfix();
    if (at(Tok::Caret)) {
      const SourceLoc loc = next().loc;
      return binary(BinOp::Pow, loc, std::move(a), unary_expr());  // right-associative
    }
    return a;
  }

  ExprPtr postfix() {
    ExprPtr a = primary();
    for (;;) {
      if (at(Tok::Dot)) {
        const SourceLoc loc = next().loc;
        auto m = make(ExprKind::Member, loc);
        m->text = ident("a member name after '.'").text;
        m->args.push_back(std::move(a));
        a = std::move(m);
      } else if (at(Tok::LBracket)) {
        const SourceLoc loc = next().loc;
        auto ix = make(ExprKind::Index, loc);
        ix->args.push_back(std::move(a));
        do {
          ExprPtr lo = expr();
          if (at(Tok::Colon)) {
            const SourceLoc cl = next().loc;
            auto r = make(ExprKind::Range, cl);
            r->args.push_back(std::move(lo));
            r->args.push_back(expr());
            lo = std::move(r);
          }
          ix->args.push_back(std::move(lo));
        } while (accept(Tok::Comma));
        expect(Tok::RBracket, "',' or ']' to close the index");
        a = std::move(ix);
      } else if (at(Tok::Quote)) {
        const SourceLoc loc = next().loc;
        auto tr = make(ExprKind::Transpose, loc);
        tr->args.push_back(std::move(a));
        a = std::move(tr);
      } else {
        return a;
      }
    }
  }

  ExprPtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::Number: {
        auto e = make(ExprKind::Number, t.loc);
        e->number = t.number;
        e->text = t.text;
        next();
        return e;
      }
      case Tok::String: {
        auto e = make(ExprKind::String, t.loc);
        e->text = t.text;
        next();
        return e;
      }
      case Tok::Ident: {
        if (t.text == "and" || t.text == "or" || t.text == "not") fail(t, "an operand");
        next();
        if (at(Tok::LParen)) {
          auto call = make(ExprKind::Call, t.loc);
          call->text = t.text;
          next();
          if (!accept(Tok::RParen)) {
            do call->args.push_back(expr());
            while (accept(Tok::Comma));
            expect(Tok::RParen, "',' or ')' to close the argument list of " + t.text);
          }
          return call;
        }
        auto e = make(ExprKind::Name, t.loc);
        e->text = t.text;
        return e;
      }
      case Tok::LParen: {
        next();
        ExprPtr e = expr();
        expect(Tok::RParen, "')'");
        return e;
      }
      case Tok::LBracket: return matrix();
      default: fail(t, "an expression");
    }
  }

  ExprPtr matrix() {
    auto m = make(ExprKind::Matrix, next().loc);
    if (at(Tok::RBracket)) fail(peek(), "at least one element in '[...]'");
    m->rows.emplace_back();
    for (;;) {
      m->rows.back().push_back(expr());
      if (accept(Tok::Comma)) continue;
      if (accept(Tok::Semicolon)) {
        m->row_form = true;
        if (at(Tok::RBracket)) break;  // `[1, 2, 3;]` is a one-row matrix
        m->rows.emplace_back();
        continue;
      }
      break;
    }
    expect(Tok::RBracket, "',', ';' or ']' in the matrix");
    return m;
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
};

}  // namespace

bool is_statement_keyword(std::string_view word) {
  for (auto w : kStatementWords)
    if (w == word) return true;
  return false;
}

FileAst parse(std::string_view text, const std::string& file) {
  return Parser(text, file).file(file);
}

ExprPtr parse_expression(std::string_view text, const std::string& file) {
  return Parser(text, file).lone_expression();
}

}  // namespace bondsim::lang
