#include "diagnostics/source_error.h"

#include <utility>

namespace bondsim {

std::string format_location(const SourceLoc& where) {
  std::string s = where.file;
  if (where.line > 0) {
    s += ":" + std::to_string(where.line);
    if (where.column > 0) s += ":" + std::to_string(where.column);
  }
  return s;
}

std::string location_prefix(const SourceLoc& where) {
  return where.file.empty() ? "" : format_location(where) + ": ";
}

std::string format_line_column(const SourceLoc& where) {
  return std::to_string(where.line) + ":" + std::to_string(where.column);
}

std::string format_error(const SourceLoc& where, const std::string& message,
                         const std::vector<std::string>& notes) {
  std::string s = location_prefix(where) + "error: " + message;
  for (const auto& n : notes) s += "\n  note: " + n;
  return s;
}

SourceError::SourceError(SourceLoc where, const std::string& message,
                         std::vector<std::string> notes)
    : std::runtime_error(format_error(where, message, notes)),
      where_(std::move(where)),
      message_(message),
      notes_(std::move(notes)) {}

}  // namespace bondsim
