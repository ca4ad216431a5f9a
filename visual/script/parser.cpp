#include "visual/script/parser.h"

#include <cmath>
#include <string>

#include "visual/script/keywords.h"
#include "visual/script/parse_shapes.h"
#include "visual/script/token_cursor.h"

namespace bondsim::visual {

namespace {

// The statement level: the system statement with its joints, Part, Set, Render, Probe;
// shapes are parse_shapes.cpp's, the pieces of statements token_cursor.cpp's.
class Parser {
 public:
  Parser(const std::vector<Token>& tokens, const std::string& file) : in_(tokens), file_(file) {}

  ast::Script run() {
    ast::Script script;
    script.file = file_;
    bool have_system = false;
    SourceLoc system_loc;
    while (in_.peek().kind != TokenKind::End) {
      const Token& t = in_.peek();
      if (t.kind == TokenKind::Semicolon) {  // an empty statement
        in_.next();
        continue;
      }
      if (t.kind != TokenKind::Word)
        in_.fail(t, std::string("a statement: ") + statement_keyword_list());
      const std::string kw = to_lower(t.text);
      if (kw == "project" || kw == "robot") {
        if (have_system)
          in_.fail(t, "one Project or Robot statement per script (the first is at " +
                   format_line_column(system_loc) + ")");
        script.system = parse_system();
        have_system = true;
        system_loc = script.system.loc;
      } else if (kw == "joint") {
        in_.fail(t, "a statement (Joint belongs to the joint list of the Project or Robot "
                 "statement, before its ';')");
      } else if (kw == "cube" || kw == "cylinder" || kw == "sphere" || kw == "cone" ||
                 kw == "prism" || kw == "module") {
        script.statements.emplace_back(parse_shape(in_, kw));
      } else if (kw == "part") {
        script.statements.emplace_back(parse_part());
      } else if (kw == "set" || kw == "render" || kw == "probe" || kw == "contact") {
        if (!have_system)
          in_.fail(t, "a Project or Robot statement before it (" + t.text +
                   " names the bodies of the system)");
        if (kw == "set") script.statements.emplace_back(parse_set());
        if (kw == "render") script.statements.emplace_back(parse_render());
        if (kw == "probe") script.statements.emplace_back(parse_probe());
        if (kw == "contact") script.statements.emplace_back(parse_contact());
      } else {
        throw SourceError(t.loc, "unknown keyword '" + t.text + "', expected a statement: " +
                                     statement_keyword_list());
      }
    }
    if (!have_system)
      in_.fail(in_.peek(), "a Project or Robot statement (the system and its joints)");
    return script;
  }

 private:
  ast::SystemDecl parse_system() {
    const Token& kw = in_.next();
    ast::SystemDecl sys;
    sys.keyword = kw.text;
    sys.loc = kw.loc;
    sys.name_loc = in_.peek().loc;
    sys.name = in_.declared_name("a system name after '" + kw.text + "'");
    sys.transform = in_.optional_transform();
    SourceLoc initial_loc, maximum_loc;
    // What may still follow the last joint read ("'on', " after its axis): named in the
    // message when something else comes.
    std::string joint_rest;
    for (;;) {
      const Token& t = in_.peek();
      if (t.kind == TokenKind::Semicolon) {
        in_.next();
        break;
      }
      if (t.kind == TokenKind::End) break;
      const std::string expected = joint_rest + "Joint, initial, maximum or ';' in the " + kw.text +
                                   " statement begun at " + format_line_column(kw.loc);
      if (t.kind != TokenKind::Word) in_.fail(t, expected);
      const std::string word = to_lower(t.text);
      if (word == "joint") {
        sys.joints.push_back(parse_joint(sys.joints, joint_rest));
      } else if (word == "initial" || word == "maximum") {
        joint_rest.clear();
        auto& list = word == "initial" ? sys.initial : sys.maximum;
        auto& where = word == "initial" ? initial_loc : maximum_loc;
        if (where.line > 0)
          throw SourceError(t.loc, "second '" + t.text + "' list, expected one (the first is at " +
                                       format_line_column(where) + ")");
        where = t.loc;
        in_.next();
        list = in_.value_list(t.text);
        if (list.empty())
          throw SourceError(where, "empty '" + t.text + "' list, expected one value per joint");
      } else if (is_statement_keyword(t.text)) {
        break;  // the joint list may end at the next statement (Table 2)
      } else {
        in_.fail(t, expected);
      }
    }
    // The lists hold the independent joints' values: a joint that follows another has
    // none of its own.
    std::size_t n = 0;
    const ast::JointDecl* mimic = nullptr;
    for (const auto& j : sys.joints) {
      if (j.follows == 0) ++n;
      if (j.follows != 0 && !mimic) mimic = &j;
    }
    const std::string per = mimic ? " (one per independent joint; joint " + std::to_string(mimic->index) +
                                        " follows joint " + std::to_string(mimic->follows) + ")"
                                  : " (one per joint)";
    if (!sys.initial.empty() && sys.initial.size() != n)
      throw SourceError(initial_loc, std::to_string(sys.initial.size()) +
                                         " initial values, expected " + std::to_string(n) + per);
    if (!sys.maximum.empty() && sys.maximum.size() != n)
      throw SourceError(maximum_loc, std::to_string(sys.maximum.size()) +
                                         " maximum values, expected " + std::to_string(n) + per);
    for (const auto& m : sys.maximum)
      if (!(m.value > 0.0))
        throw SourceError(m.loc, "limit " + format_plain(m.value) +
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

  // "Joint k [(T)] TYPE AXIS [on m] [follows j [times A] [plus B]]", k = earlier.size() + 1;
  // `rest` gets what the joint could still have taken.
  ast::JointDecl parse_joint(const std::vector<ast::JointDecl>& earlier, std::string& rest) {
    const int expected_index = static_cast<int>(earlier.size()) + 1;
    const Token& kw = in_.next();
    ast::JointDecl j;
    j.loc = kw.loc;
    const Token& num = in_.peek();
    const double k = in_.number("a joint number after 'Joint'");
    if (k != expected_index)
      throw SourceError(num.loc, "joint " + num.text + ", expected joint " +
                                     std::to_string(expected_index) +
                                     " (joints are numbered 1, 2, 3, ... in order)");
    j.index = expected_index;
    j.offset = in_.optional_transform();
    const Token& type = in_.peek();
    const std::string t = type.kind == TokenKind::Word ? to_lower(type.text) : "";
    if (t == "revolute") {
      j.type = JointType::Revolute;
    } else if (t == "prismatic") {
      j.type = JointType::Prismatic;
    } else {
      in_.fail(type, "'revolute' or 'prismatic' (the joint type)");
    }
    in_.next();
    const Token& axis = in_.peek();
    j.axis = axis.kind == TokenKind::Word ? axis_letter(axis.text) : -1;
    if (j.axis < 0) in_.fail(axis, "an axis x, y or z (the joint axis)");
    in_.next();
    j.parent = expected_index - 1;
    rest = "'on', 'follows', ";
    if (in_.at_word("on")) {
      in_.next();
      j.parent_loc = in_.peek().loc;
      j.parent = parent_body(expected_index);
      rest = "'follows', ";
    }
    if (in_.at_word("follows")) {
      in_.next();
      j.follows_loc = in_.peek().loc;
      j.follows = leader_joint(earlier);
      rest = "'times', 'plus', ";
      const std::string law = " (joint " + std::to_string(expected_index) + " = A * joint " +
                              std::to_string(j.follows) + " + B)";
      if (in_.at_word("times")) {
        in_.next();
        j.times_loc = in_.peek().loc;
        j.times = in_.number("a number A after 'times'" + law);
        rest = "'plus', ";
      }
      if (in_.at_word("plus")) {
        in_.next();
        j.plus_loc = in_.peek().loc;
        j.plus = in_.number("a number B (" + std::string(j.type == JointType::Revolute ? "deg" : "mm") +
                            ") after 'plus'" + law);
        rest.clear();
      }
    }
    return j;
  }

  // The j of "follows j": an earlier joint that is not itself a mimic joint.
  int leader_joint(const std::vector<ast::JointDecl>& earlier) {
    const int k = static_cast<int>(earlier.size()) + 1;
    const Token& t = in_.peek();
    const std::string range = k == 1   ? "an earlier joint (joint 1 is the first)"
                              : k == 2 ? "joint 1"
                                       : "a joint from 1 to " + std::to_string(k - 1);
    const std::string why = " (the independent joint that joint " + std::to_string(k) + " follows)";
    if (t.kind != TokenKind::Number) in_.fail(t, range + " after 'follows'" + why);
    const double j = in_.next().number;
    if (j != std::floor(j) || j < 1)
      throw SourceError(t.loc, "'" + t.text + "' after 'follows', expected " + range + why);
    if (j >= k)
      throw SourceError(t.loc, "joint " + t.text + " after 'follows', expected " + range + why);
    const ast::JointDecl& leader = earlier[static_cast<std::size_t>(j) - 1];
    if (leader.follows != 0)
      throw SourceError(t.loc, "joint " + t.text + " after 'follows', itself following joint " +
                                   std::to_string(leader.follows) + ", expected an independent joint (joint " +
                                   std::to_string(k) + " may follow joint " + std::to_string(leader.follows) +
                                   " directly)");
    return static_cast<int>(j);
  }

  // The m of "on m": the base (0) or the body of a joint before joint k.
  int parent_body(int k) {
    const Token& t = in_.peek();
    const std::string range = k == 1 ? "body 0" : "a body from 0 to " + std::to_string(k - 1);
    const std::string why = " (joint " + std::to_string(k) +
                            " hangs on the base, 0, or on an earlier joint's body)";
    if (t.kind != TokenKind::Number) in_.fail(t, range + " after 'on'" + why);
    const double m = in_.next().number;
    if (m != std::floor(m) || m < 0)
      throw SourceError(t.loc, "'" + t.text + "' after 'on', expected " + range + why);
    if (m >= k)
      throw SourceError(t.loc, "body " + t.text + " after 'on', expected " + range + why);
    return static_cast<int>(m);
  }


  ast::PartDecl parse_part() {
    const Token& key = in_.next();
    ast::PartDecl p;
    p.loc = key.loc;
    p.name_loc = in_.peek().loc;
    p.name = in_.declared_name("a part name (the mesh file's name without extension)");
    if (in_.at_word("scale")) {
      in_.next();
      p.scale = in_.positive("scale: the factor that turns the file's units into mm");
    }
    in_.expect_end(key.text, key.loc);
    return p;
  }

  ast::SetDecl parse_set() {
    const Token& key = in_.next();
    ast::SetDecl s;
    s.loc = key.loc;
    s.target = in_.name_ref("a set name, or a body SYSTEM or SYSTEM#k, after 'Set'");
    if (!in_.at_word("add")) in_.fail(in_.peek(), "'add' after the set's name");
    in_.next();
    const std::string item_what = "a shape, part or set name to add";
    do {
      ast::SetItem item;
      item.ref = in_.name_ref(item_what);
      item.transform = in_.optional_transform();
      s.items.push_back(std::move(item));
    } while (in_.peek().kind == TokenKind::Word && !is_statement_keyword(in_.peek().text));
    in_.expect_end(key.text, key.loc);
    return s;
  }

  ast::RenderDecl parse_render() {
    const Token& key = in_.next();
    ast::RenderDecl r;
    r.loc = key.loc;
    r.body = in_.name_ref("a body SYSTEM or SYSTEM#k after 'Render'");
    if (in_.at_word("color") || in_.at_word("colour")) {
      in_.next();
      Eigen::Vector3d c;
      for (int i = 0; i < 3; ++i) c[i] = in_.number("three numbers r g b (0 to 1) after 'color'");
      r.color = c;
    }
    if (in_.peek().kind != TokenKind::Semicolon)
      in_.fail(in_.peek(), std::string(r.color ? "';'" : "'color' or ';'") + " to end the " +
                               key.text + " statement begun at " + format_line_column(key.loc));
    in_.next();
    return r;
  }

  ast::ProbeDecl parse_probe() {
    const Token& key = in_.next();
    ast::ProbeDecl p;
    p.loc = key.loc;
    p.name_loc = in_.peek().loc;
    p.name = in_.declared_name("a probe name after 'Probe'");
    p.body = in_.name_ref("the body SYSTEM or SYSTEM#k the probe point is fixed in");
    p.local = in_.optional_transform();
    if (in_.at_word("refer")) {
      in_.next();
      p.refer = in_.name_ref("a body SYSTEM or SYSTEM#k after 'refer'");
    }
    if (in_.peek().kind != TokenKind::Semicolon)
      in_.fail(in_.peek(), std::string(p.refer ? "';'" : "'refer' or ';'") + " to end the " +
                               key.text + " statement begun at " + format_line_column(key.loc));
    in_.next();
    return p;
  }

  ast::ContactDecl parse_contact() {
    const Token& key = in_.next();
    ast::ContactDecl c;
    c.loc = key.loc;
    c.name_loc = in_.peek().loc;
    c.name = in_.declared_name("a contact name after 'Contact'");
    const std::string side = "a body SYSTEM or SYSTEM#k, or a set added to one";
    c.body_a = in_.name_ref(side + " (the contact's body A)");
    c.body_b = in_.name_ref(side + " (the contact's body B)");
    bool has_margin = false;
    if (in_.at_word("margin")) {
      has_margin = true;
      in_.next();
      c.margin = in_.non_negative(
          "margin: the distance (mm) below which contact points are reported");
    }
    if (in_.peek().kind != TokenKind::Semicolon)
      in_.fail(in_.peek(), std::string(has_margin ? "';'" : "'margin' or ';'") + " to end the " +
                               key.text + " statement begun at " + format_line_column(key.loc));
    in_.next();
    return c;
  }

  TokenCursor in_;
  std::string file_;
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
