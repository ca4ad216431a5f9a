#pragma once
// Splits model text into tokens.  Comments are `// to end of line` and `/* ... */`.
// Positions are 1-based lines and columns (a column counts bytes; a tab is one).

#include <string>
#include <string_view>
#include <vector>

#include "bondsim/lang/token.h"

namespace bondsim::lang {

// Throws SourceError at the offending character; the last token is always Tok::End.
std::vector<Token> tokenize(std::string_view text, const std::string& file);

}  // namespace bondsim::lang
