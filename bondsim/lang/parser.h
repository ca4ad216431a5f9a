#pragma once
// Recursive-descent parser: tokens -> FileAst.  The grammar is in
// docs/modelling-language.md; every error is FILE:LINE:COL: error: found X, expected Y.

#include <string>
#include <string_view>

#include "bondsim/lang/ast.h"

namespace bondsim::lang {

// Parses one file's text.  `file` is the name used in diagnostics and SourceLocs.
FileAst parse(std::string_view text, const std::string& file);

// Parses a lone expression (for `--set` values and tests).
ExprPtr parse_expression(std::string_view text, const std::string& file);

// True for the words that begin a statement and so cannot name a component.
bool is_statement_keyword(std::string_view word);

}  // namespace bondsim::lang
