#pragma once
// The words the language reserves, compared case-insensitively.  Statement keywords
// cannot be used as names: they are how an unterminated statement is recognised.

#include <string>
#include <string_view>

namespace bondsim::visual {

std::string to_lower(std::string_view s);

// Project, Robot, Joint, cube, cylinder, sphere, cone, prism, module, Part, Set,
// Render, Probe.
bool is_statement_keyword(std::string_view word);

// For messages: "Project, Robot, cube, ..."
const char* statement_keyword_list();

}  // namespace bondsim::visual
