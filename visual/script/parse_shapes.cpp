#include "visual/script/parse_shapes.h"

#include <string>
#include <vector>

namespace bondsim::visual {

namespace {

// A sphere has about resolution^2 / 2 vertices: 1000 (half a million) is as fine as
// anything drawn needs, and keeps a typo from asking for gigabytes.
int resolution(TokenCursor& in) {
  return in.integer("a whole number from 3 to 1000 (resolution: facets around the axis)", 3, 1000);
}

ast::Prism parse_prism(TokenCursor& in, const Token& key) {
  ast::Prism p;
  std::vector<TokenCursor::Option> o = {
      {"length", true, [&] { p.length = in.positive("length, mm"); }},
      {"polygon", true, [&] {
         const auto values = in.value_list("polygon");
         if (values.size() % 2 != 0)
           throw SourceError(values.back().loc,
                             "an x without its y, expected the polygon as pairs x y");
         if (values.size() < 6)
           throw SourceError(values.empty() ? key.loc : values.front().loc,
                             std::to_string(values.size() / 2) +
                                 " polygon points, expected at least 3");
         for (std::size_t i = 0; i < values.size(); i += 2)
           p.polygon.emplace_back(values[i].value, values[i + 1].value);
       }}};
  in.options(o, key.text, key.loc);
  return p;
}

ast::Module parse_module(TokenCursor& in, const Token& key) {
  ast::Module m;
  if (!in.at_word("vertices")) in.fail(in.peek(), "'vertices' after the module's name");
  in.next();
  const auto values = in.value_list("vertices");
  if (values.size() % 3 != 0 || values.size() < 9)
    throw SourceError(values.empty() ? key.loc : values.back().loc,
                      std::to_string(values.size()) +
                          " vertex coordinates, expected at least 3 vertices as x y z triples");
  for (std::size_t i = 0; i < values.size(); i += 3)
    m.vertices.emplace_back(values[i].value, values[i + 1].value, values[i + 2].value);
  if (!in.at_word("faces")) in.fail(in.peek(), "'faces' after the module's vertices");
  in.next();
  if (in.peek().kind != TokenKind::LParen) in.fail(in.peek(), "'(' after 'faces'");
  in.next();
  const int last = static_cast<int>(m.vertices.size()) - 1;
  const std::string index_what = "a vertex index from 0 to " + std::to_string(last);
  while (in.peek().kind == TokenKind::LParen) {
    const Token& open = in.next();
    std::vector<int> face;
    while (in.peek().kind == TokenKind::Number) face.push_back(in.integer(index_what, 0, last));
    if (in.peek().kind != TokenKind::RParen) in.fail(in.peek(), index_what + " or ')' in the face");
    if (face.size() < 3)
      throw SourceError(open.loc, "a face of " + std::to_string(face.size()) +
                                      " vertices, expected at least 3");
    in.next();
    m.faces.push_back(std::move(face));
  }
  if (in.peek().kind != TokenKind::RParen)
    in.fail(in.peek(), "'(' to begin a face or ')' to end the faces");
  if (m.faces.empty()) in.fail(in.peek(), "at least one face '(i j k ...)'");
  in.next();
  return m;
}

}  // namespace

ast::ShapeDecl parse_shape(TokenCursor& in, const std::string& kw) {
  const Token& key = in.next();
  ast::ShapeDecl decl;
  decl.keyword = key.text;
  decl.loc = key.loc;
  decl.name_loc = in.peek().loc;
  decl.name = in.declared_name("a name for the " + key.text);
  if (kw == "cube") {
    ast::Cube c;
    c.size.x() = in.positive("the size along x, mm");
    c.size.y() = in.positive("the size along y, mm");
    c.size.z() = in.positive("the size along z, mm");
    decl.shape = c;
  } else if (kw == "cylinder") {
    ast::Cylinder c;
    std::vector<TokenCursor::Option> o = {
        {"diameter", true, [&] { c.diameter = in.positive("diameter, mm"); }},
        {"length", true, [&] { c.length = in.positive("length, mm"); }},
        {"resolution", false, [&] { c.resolution = resolution(in); }}};
    in.options(o, key.text, key.loc);
    decl.shape = c;
  } else if (kw == "sphere") {
    ast::Sphere s;
    std::vector<TokenCursor::Option> o = {
        {"diameter", true, [&] { s.diameter = in.positive("diameter, mm"); }},
        {"resolution", false, [&] { s.resolution = resolution(in); }}};
    in.options(o, key.text, key.loc);
    decl.shape = s;
  } else if (kw == "cone") {
    ast::Cone c;
    std::vector<TokenCursor::Option> o = {
        {"diameter", true, [&] { c.diameter = in.positive("base diameter, mm"); }},
        {"length", true, [&] { c.length = in.positive("length, mm"); }},
        {"top", false, [&] { c.top = in.non_negative("top diameter, mm"); }},
        {"resolution", false, [&] { c.resolution = resolution(in); }}};
    in.options(o, key.text, key.loc);
    decl.shape = c;
  } else if (kw == "prism") {
    decl.shape = parse_prism(in, key);
  } else {
    decl.shape = parse_module(in, key);
  }
  in.expect_end(key.text, key.loc);
  return decl;
}

}  // namespace bondsim::visual
