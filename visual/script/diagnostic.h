#pragma once
// Located diagnostics of the scene-script front end.  Every problem in a script is a
// ScriptError whose what() is the complete printable text
//   FILE:LINE:COL: error: <what was found>, expected <what>
// followed by optional "  note: ..." lines (e.g. the folders a missing part was
// searched in).  Warnings (a pose beyond a joint limit, a body never rendered) are
// plain strings printed by the caller: they do not stop anything.

#include <stdexcept>
#include <string>
#include <vector>

namespace bondsim::visual {

// 1-based line and column, columns counted in bytes (scripts are ASCII).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

std::string format_location(const SourceLoc& where);

class ScriptError : public std::runtime_error {
 public:
  ScriptError(SourceLoc where, const std::string& message, std::vector<std::string> notes = {});

  const SourceLoc& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  SourceLoc where_;
  std::string message_;
  std::vector<std::string> notes_;
};

}  // namespace bondsim::visual
