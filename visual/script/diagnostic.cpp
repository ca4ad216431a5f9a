#include "visual/script/diagnostic.h"

namespace bondsim::visual {

std::string format_location(const SourceLoc& where) {
  std::string s = where.file;
  if (where.line > 0) {
    s += ":" + std::to_string(where.line);
    if (where.column > 0) s += ":" + std::to_string(where.column);
  }
  return s;
}

namespace {
std::string full_text(const SourceLoc& where, const std::string& message,
                      const std::vector<std::string>& notes) {
  std::string s;
  if (!where.file.empty()) s += format_location(where) + ": ";
  s += "error: " + message;
  for (const auto& n : notes) s += "\n  note: " + n;
  return s;
}
}  // namespace

ScriptError::ScriptError(SourceLoc where, const std::string& message,
                         std::vector<std::string> notes)
    : std::runtime_error(full_text(where, message, notes)),
      where_(std::move(where)),
      message_(message),
      notes_(std::move(notes)) {}

}  // namespace bondsim::visual
