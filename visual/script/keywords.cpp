#include "visual/script/keywords.h"

#include <algorithm>
#include <array>

namespace bondsim::visual {

std::string to_lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  });
  return out;
}

bool is_statement_keyword(std::string_view word) {
  static constexpr std::array<std::string_view, 14> kKeywords = {
      "project", "robot", "joint", "cube", "cylinder", "sphere", "cone",
      "prism", "module", "part", "set", "render", "probe", "contact"};
  const std::string lower = to_lower(word);
  return std::find(kKeywords.begin(), kKeywords.end(), lower) != kKeywords.end();
}

const char* statement_keyword_list() {
  return "Project, Robot, cube, cylinder, sphere, cone, prism, module, Part, Set, Render, "
         "Probe or Contact";
}

}  // namespace bondsim::visual
