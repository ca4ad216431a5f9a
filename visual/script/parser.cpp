#include "visual/script/parser.h"

#include <array>
#include <cmath>
#include <functional>

#include "visual/script/keywords.h"

namespace bondsim::visual {

namespace {

std::string at(const SourceLoc& loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

// 0, 1, 2 for a lone axis letter (either case), -1 otherwise.
int axis_letter(std::string_view word) {
  if (word.size() != 1) return -1;
  const char c = word[0];
  if (c == 'x' || c == 'X') return 0;
  if (c == 'y' || c == 'Y') return 1;
  if (c == 'z' || c == 'Z') return 2;
  return -1;
}

// An axis letter with its value glued on: "x173.648", "y-500", "Z+.5".
bool looks_glued_axis(std::string_view word) {
  if (word.size() < 2 || axis_letter(word.substr(0, 1)) < 0) return false;
  const char c = word[1];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, const std::string& file)
      : tokens_(tokens), file_(file) {}

  ast::Script run() {
    ast::Script script;
    script.file = file_;
    bool have_system = false;
    SourceLoc system_loc;
    while (peek().kind != TokenKind::End) {
      const Token& t = peek();
      if (t.kind == TokenKind::Semicolon) {  // an empty statement
        next();
        continue;
      }
      if (t.kind != TokenKind::Word)
        fail(t, std::string("a statement: ") + statement_keyword_list());
      const std::string kw = to_lower(t.text);
      if (kw == "project" || kw == "robot") {
        if (have_system)
          fail(t, "one Project or Robot statement per script (the first is at " +
                      at(system_loc) + ")");
        script.system = parse_system();
        have_system = true;
        system_loc = script.system.loc;
      } else if (kw == "joint") {
        fail(t, "a statement (Joint belongs to the joint list of the Project or Robot "
                "statement, before its ';')");
      } else if (kw == "cube" || kw == "cylinder" || kw == "sphere" || kw == "cone" ||
                 kw == "prism" || kw == "module") {
        script.statements.emplace_back(parse_shape(kw));
      } else if (kw == "part") {
        script.statements.emplace_back(parse_part());
      } else if (kw == "set" || kw == "render" || kw == "probe") {
        if (!have_system)
          fail(t, "a Project or Robot statement before it (" + t.text +
                      " names the bodies of the system)");
        if (kw == "set") script.statements.emplace_back(parse_set());
        if (kw == "render") script.statements.emplace_back(parse_render());
        if (kw == "probe") script.statements.emplace_back(parse_probe());
      } else {
        throw ScriptError(t.loc, "unknown keyword '" + t.text + "', expected a statement: " +
                                     statement_keyword_list());
      }
    }
    if (!have_system) fail(peek(), "a Project or Robot statement (the system and its joints)");
    return script;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    const std::size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool at_word(std::string_view lower_keyword) const {
    return peek().kind == TokenKind::Word && to_lower(peek().text) == lower_keyword;
  }

  [[noreturn]] void fail(const Token& found, const std::string& expected) const {
    throw ScriptError(found.loc, describe(found) + ", expected " + expected);
  }

  void expect_end(const std::string& what, const SourceLoc& begun) {
    if (peek().kind != TokenKind::Semicolon)
      fail(peek(), "';' to end the " + what + " statement begun at " + at(begun));
    next();
  }

  double number(const std::string& what) {
    if (peek().kind != TokenKind::Number) fail(peek(), what);
    return next().number;
  }
  double positive(const std::string& what) {
    const Token& t = peek();
    const double v = number("a positive number (" + what + ")");
    if (!(v > 0.0)) fail(t, "a positive number (" + what + ")");
    return v;
  }
  double non_negative(const std::string& what) {
    const Token& t = peek();
    const double v = number("a number >= 0 (" + what + ")");
    if (v < 0.0) fail(t, "a number >= 0 (" + what + ")");
    return v;
  }
  int integer(const std::string& what, int min, int max) {
    const Token& t = peek();
    const double v = number(what);
    if (v != std::floor(v) || v < min || v > max) fail(t, what);
    return static_cast<int>(v);
  }

  // A name being declared: a Word that is not a statement keyword and has no '#'.
  std::string declared_name(const std::string& what) {
    const Token& t = peek();
    if (t.kind != TokenKind::Word) fail(t, what);
    if (is_statement_keyword(t.text))
      throw ScriptError(t.loc, "keyword '" + t.text + "', expected " + what);
    if (t.text.find('#') != std::string::npos)
      throw ScriptError(t.loc, "'" + t.text + "', expected " + what +
                                   " without '#' ('#k' names body k of the system)");
    return next().text;
  }

  ast::NameRef name_ref(const std::string& what) {
    const Token& t = peek();
    if (t.kind != TokenKind::Word) fail(t, what);
    if (is_statement_keyword(t.text))
      throw ScriptError(t.loc, "keyword '" + t.text + "', expected " + what);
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
        throw ScriptError(t.loc, "bad body index '" + index + "' in '" + t.text +
                                     "', expected a whole number after '#'");
      ref.body_index = std::stoi(index);
    }
    return ref;
  }

  // "( shift x a y b z c euler p q r ... )"
  ast::Transform transform() {
    const Token& open = next();  // '(' checked by the caller
    ast::Transform tr;
    tr.loc = open.loc;
    const std::string close = "'shift', 'euler' or ')' to close the transform opened at " +
                              at(open.loc);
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

  void shift_values(Eigen::Vector3d& values) {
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
        throw ScriptError(t.loc, "bad number '" + t.text.substr(1) + "' in '" + t.text +
                                     "', expected an axis letter and a decimal number");
      }
      if (seen[static_cast<std::size_t>(axis)])
        throw ScriptError(t.loc, "axis '" + t.text.substr(0, 1) +
                                     "' given twice in one shift, expected each of x, y, z "
                                     "at most once");
      seen[static_cast<std::size_t>(axis)] = true;
      values[axis] = v;
      ++count;
    }
    if (count == 0) fail(peek(), "an axis x, y or z and a distance after 'shift'");
  }

  ast::Transform optional_transform() {
    if (peek().kind == TokenKind::LParen) return transform();
    return {};
  }

  // "( v v v ... )" after initial / maximum.
  std::vector<ast::Number> value_list(const std::string& keyword) {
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

  ast::SystemDecl parse_system() {
    const Token& kw = next();
    ast::SystemDecl sys;
    sys.keyword = kw.text;
    sys.loc = kw.loc;
    sys.name_loc = peek().loc;
    sys.name = declared_name("a system name after '" + kw.text + "'");
    sys.transform = optional_transform();
    SourceLoc initial_loc, maximum_loc;
    for (;;) {
      const Token& t = peek();
      if (t.kind == TokenKind::Semicolon) {
        next();
        break;
      }
      if (t.kind == TokenKind::End) break;
      if (t.kind != TokenKind::Word)
        fail(t, "Joint, initial, maximum or ';' in the " + kw.text + " statement begun at " +
                    at(kw.loc));
      const std::string word = to_lower(t.text);
      if (word == "joint") {
        sys.joints.push_back(parse_joint(static_cast<int>(sys.joints.size()) + 1));
      } else if (word == "initial" || word == "maximum") {
        auto& list = word == "initial" ? sys.initial : sys.maximum;
        auto& where = word == "initial" ? initial_loc : maximum_loc;
        if (where.line > 0)
          throw ScriptError(t.loc, "second '" + t.text + "' list, expected one (the first is at " +
                                       at(where) + ")");
        where = t.loc;
        next();
        list = value_list(t.text);
        if (list.empty())
          throw ScriptError(where, "empty '" + t.text + "' list, expected one value per joint");
      } else if (is_statement_keyword(t.text)) {
        break;  // the joint list may end at the next statement (Table 2)
      } else {
        fail(t, "Joint, initial, maximum or ';' in the " + kw.text + " statement begun at " +
                    at(kw.loc));
      }
    }
    const std::size_t n = sys.joints.size();
    if (!sys.initial.empty() && sys.initial.size() != n)
      throw ScriptError(initial_loc, std::to_string(sys.initial.size()) +
                                         " initial values, expected " + std::to_string(n) +
                                         " (one per joint)");
    if (!sys.maximum.empty() && sys.maximum.size() != n)
      throw ScriptError(maximum_loc, std::to_string(sys.maximum.size()) +
                                         " maximum values, expected " + std::to_string(n) +
                                         " (one per joint)");
    for (const auto& m : sys.maximum)
      if (!(m.value > 0.0))
        throw ScriptError(m.loc, "limit " + format_plain(m.value) +
                                     ", expected a positive limit (the joint moves within "
                                     "-limit..+limit)");
    return sys;
  }

  static std::string format_plain(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  ast::JointDecl parse_joint(int expected_index) {
    const Token& kw = next();
    ast::JointDecl j;
    j.loc = kw.loc;
    const Token& num = peek();
    const double k = number("a joint number after 'Joint'");
    if (k != expected_index)
      throw ScriptError(num.loc, "joint " + num.text + ", expected joint " +
                                     std::to_string(expected_index) +
                                     " (joints are numbered 1, 2, 3, ... in order)");
    j.index = expected_index;
    j.offset = optional_transform();
    const Token& type = peek();
    const std::string t = type.kind == TokenKind::Word ? to_lower(type.text) : "";
    if (t == "revolute") {
      j.type = JointType::Revolute;
    } else if (t == "prismatic") {
      j.type = JointType::Prismatic;
    } else {
      fail(type, "'revolute' or 'prismatic' (the joint type)");
    }
    next();
    const Token& axis = peek();
    j.axis = axis.kind == TokenKind::Word ? axis_letter(axis.text) : -1;
    if (j.axis < 0) fail(axis, "an axis x, y or z (the joint axis)");
    next();
    return j;
  }

  // Keyword-value options in any order, each at most once, until ';'.
  struct Option {
    const char* key;
    bool required;
    std::function<void()> read;
    bool seen = false;
  };
  void options(std::vector<Option>& opts, const std::string& what, const SourceLoc& begun) {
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
        fail(t, keys + " or ';' to end the " + what + " statement begun at " + at(begun));
      if (hit->seen)
        throw ScriptError(t.loc, "'" + t.text + "' given twice, expected each of " + keys +
                                     " at most once");
      next();
      hit->read();
      hit->seen = true;
    }
    for (const auto& o : opts)
      if (o.required && !o.seen)
        fail(peek(), std::string("'") + o.key + "' before the end of the " + what +
                         " statement begun at " + at(begun));
  }

  int resolution() {
    return integer("a whole number from 3 to 100000 (resolution: facets around the axis)", 3,
                   100000);
  }

  ast::ShapeDecl parse_shape(const std::string& kw) {
    const Token& key = next();
    ast::ShapeDecl decl;
    decl.keyword = key.text;
    decl.loc = key.loc;
    decl.name_loc = peek().loc;
    decl.name = declared_name("a name for the " + key.text);
    if (kw == "cube") {
      ast::Cube c;
      c.size.x() = positive("the size along x, mm");
      c.size.y() = positive("the size along y, mm");
      c.size.z() = positive("the size along z, mm");
      decl.shape = c;
    } else if (kw == "cylinder") {
      ast::Cylinder c;
      std::vector<Option> o = {
          {"diameter", true, [&] { c.diameter = positive("diameter, mm"); }},
          {"length", true, [&] { c.length = positive("length, mm"); }},
          {"resolution", false, [&] { c.resolution = resolution(); }}};
      options(o, key.text, key.loc);
      decl.shape = c;
    } else if (kw == "sphere") {
      ast::Sphere s;
      std::vector<Option> o = {
          {"diameter", true, [&] { s.diameter = positive("diameter, mm"); }},
          {"resolution", false, [&] { s.resolution = resolution(); }}};
      options(o, key.text, key.loc);
      decl.shape = s;
    } else if (kw == "cone") {
      ast::Cone c;
      std::vector<Option> o = {
          {"diameter", true, [&] { c.diameter = positive("base diameter, mm"); }},
          {"length", true, [&] { c.length = positive("length, mm"); }},
          {"top", false, [&] { c.top = non_negative("top diameter, mm"); }},
          {"resolution", false, [&] { c.resolution = resolution(); }}};
      options(o, key.text, key.loc);
      decl.shape = c;
    } else if (kw == "prism") {
      decl.shape = parse_prism(key);
    } else {
      decl.shape = parse_module(key);
    }
    expect_end(key.text, key.loc);
    return decl;
  }

  ast::Prism parse_prism(const Token& key) {
    ast::Prism p;
    std::vector<Option> o = {
        {"length", true, [&] { p.length = positive("length, mm"); }},
        {"polygon", true, [&] {
           const auto values = value_list("polygon");
           if (values.size() % 2 != 0)
             throw ScriptError(values.back().loc,
                               "an x without its y, expected the polygon as pairs x y");
           if (values.size() < 6)
             throw ScriptError(values.front().loc,
                               std::to_string(values.size() / 2) +
                                   " polygon points, expected at least 3");
           for (std::size_t i = 0; i < values.size(); i += 2)
             p.polygon.emplace_back(values[i].value, values[i + 1].value);
         }}};
    options(o, key.text, key.loc);
    return p;
  }

  ast::Module parse_module(const Token& key) {
    ast::Module m;
    if (!at_word("vertices")) fail(peek(), "'vertices' after the module's name");
    next();
    const auto values = value_list("vertices");
    if (values.size() % 3 != 0 || values.size() < 9)
      throw ScriptError(values.empty() ? key.loc : values.back().loc,
                        std::to_string(values.size()) +
                            " vertex coordinates, expected at least 3 vertices as x y z triples");
    for (std::size_t i = 0; i < values.size(); i += 3)
      m.vertices.emplace_back(values[i].value, values[i + 1].value, values[i + 2].value);
    if (!at_word("faces")) fail(peek(), "'faces' after the module's vertices");
    next();
    if (peek().kind != TokenKind::LParen) fail(peek(), "'(' after 'faces'");
    next();
    const int last = static_cast<int>(m.vertices.size()) - 1;
    const std::string index_what = "a vertex index from 0 to " + std::to_string(last);
    while (peek().kind == TokenKind::LParen) {
      const Token& open = next();
      std::vector<int> face;
      while (peek().kind == TokenKind::Number) face.push_back(integer(index_what, 0, last));
      if (peek().kind != TokenKind::RParen) fail(peek(), index_what + " or ')' in the face");
      if (face.size() < 3)
        throw ScriptError(open.loc, "a face of " + std::to_string(face.size()) +
                                        " vertices, expected at least 3");
      next();
      m.faces.push_back(std::move(face));
    }
    if (peek().kind != TokenKind::RParen) fail(peek(), "'(' to begin a face or ')' to end the faces");
    if (m.faces.empty()) fail(peek(), "at least one face '(i j k ...)'");
    next();
    return m;
  }

  ast::PartDecl parse_part() {
    const Token& key = next();
    ast::PartDecl p;
    p.loc = key.loc;
    p.name_loc = peek().loc;
    p.name = declared_name("a part name (the mesh file's name without extension)");
    if (at_word("scale")) {
      next();
      p.scale = positive("scale: the factor that turns the file's units into mm");
    }
    expect_end(key.text, key.loc);
    return p;
  }

  ast::SetDecl parse_set() {
    const Token& key = next();
    ast::SetDecl s;
    s.loc = key.loc;
    s.target = name_ref("a set name, or a body SYSTEM or SYSTEM#k, after 'Set'");
    if (!at_word("add")) fail(peek(), "'add' after the set's name");
    next();
    const std::string item_what = "a shape, part or set name to add";
    do {
      ast::SetItem item;
      item.ref = name_ref(item_what);
      item.transform = optional_transform();
      s.items.push_back(std::move(item));
    } while (peek().kind == TokenKind::Word && !is_statement_keyword(peek().text));
    expect_end(key.text, key.loc);
    return s;
  }

  ast::RenderDecl parse_render() {
    const Token& key = next();
    ast::RenderDecl r;
    r.loc = key.loc;
    r.body = name_ref("a body SYSTEM or SYSTEM#k after 'Render'");
    if (at_word("color") || at_word("colour")) {
      next();
      Eigen::Vector3d c;
      for (int i = 0; i < 3; ++i) c[i] = number("three numbers r g b (0 to 1) after 'color'");
      r.color = c;
    }
    if (peek().kind != TokenKind::Semicolon)
      fail(peek(), std::string(r.color ? "';'" : "'color' or ';'") + " to end the " + key.text +
                       " statement begun at " + at(key.loc));
    next();
    return r;
  }

  ast::ProbeDecl parse_probe() {
    const Token& key = next();
    ast::ProbeDecl p;
    p.loc = key.loc;
    p.name_loc = peek().loc;
    p.name = declared_name("a probe name after 'Probe'");
    p.body = name_ref("the body SYSTEM or SYSTEM#k the probe point is fixed in");
    p.local = optional_transform();
    if (at_word("refer")) {
      next();
      p.refer = name_ref("a body SYSTEM or SYSTEM#k after 'refer'");
    }
    if (peek().kind != TokenKind::Semicolon)
      fail(peek(), std::string(p.refer ? "';'" : "'refer' or ';'") + " to end the " + key.text +
                       " statement begun at " + at(key.loc));
    next();
    return p;
  }

  const std::vector<Token>& tokens_;
  std::string file_;
  std::size_t pos_ = 0;
};

}  // namespace

ast::Script parse_script(const std::vector<Token>& tokens, const std::string& file) {
  if (tokens.empty() || tokens.back().kind != TokenKind::End)
    throw std::invalid_argument("parse_script: token list must end with an End token");
  return Parser(tokens, file).run();
}

ast::Script parse_script_text(std::string_view text, const std::string& file) {
  return parse_script(tokenize(text, file), file);
}

}  // namespace bondsim::visual
