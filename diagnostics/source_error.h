#pragma once
// The one diagnostics type of both programs: where a thing came from in a text the user
// wrote (a model, a library file, a scene script, a trajectory CSV), and the error thrown
// for a problem found there.  Every stage uses it, so it sits below all of them and
// depends on nothing but the standard library.  what() is the full, printable text:
//   FILE:LINE:COL: error: <what was found>, expected <what>
// followed by optional "  note: ..." lines (e.g. where a name was first declared).

#include <stdexcept>
#include <string>
#include <vector>

namespace bondsim {

// 1-based line and column, columns counted in bytes; 0 means unknown (a whole file, or
// a thing derived by the engine that has no place in the text).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

// "FILE:LINE:COL", leaving out the parts that are unknown ("FILE" for a whole file).
std::string format_location(const SourceLoc& where);

// "FILE:LINE:COL: " to begin a message about a place; "" when the file is unknown (a
// thing the engine derived).
std::string location_prefix(const SourceLoc& where);

// "LINE:COL", for pointing at another place in the same file.
std::string format_line_column(const SourceLoc& where);

// "FILE:LINE:COL: error: MESSAGE" and a "\n  note: NOTE" line per note; with no file,
// "error: MESSAGE".
std::string format_error(const SourceLoc& where, const std::string& message,
                         const std::vector<std::string>& notes = {});

class SourceError : public std::runtime_error {
 public:
  SourceError(SourceLoc where, const std::string& message, std::vector<std::string> notes = {});

  const SourceLoc& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  SourceLoc where_;
  std::string message_;
  std::vector<std::string> notes_;
};

}  // namespace bondsim
