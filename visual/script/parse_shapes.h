#pragma once
// The shape statements: cube, cylinder, sphere, cone, prism, module (their syntax is in
// docs/scene-language.md, their geometry in visual/mesh/primitives.h).

#include <string>

#include "visual/script/ast.h"
#include "visual/script/token_cursor.h"

namespace bondsim::visual {

// At the shape keyword; `keyword` is it in lower case.  Reads through the ';'.
ast::ShapeDecl parse_shape(TokenCursor& in, const std::string& keyword);

}  // namespace bondsim::visual
