#pragma once
// Tokens -> syntax tree (ast.h).  The grammar is in docs/scene-language.md.  Errors
// are SourceError at the offending token: "FILE:LINE:COL: error: <found>, expected
// <what>".

#include <string>
#include <string_view>
#include <vector>

#include "visual/script/ast.h"
#include "visual/script/lexer.h"

namespace bondsim::visual {

ast::Script parse_script(const std::vector<Token>& tokens, const std::string& file);

// tokenize() then parse_script().
ast::Script parse_script_text(std::string_view text, const std::string& file);

}  // namespace bondsim::visual
