#pragma once
// The one error type of the engine for problems in a model: the front end throws it for
// syntax and elaboration errors, the back end for structural problems (a singular
// system names its equations' locations).  what() is the full, printable text:
//   FILE:LINE:COL: error: <what was found>, expected <what>
// followed by optional "note:" lines.

#include <stdexcept>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::dae {

class ModelError : public std::runtime_error {
 public:
  ModelError(SourceLoc where, const std::string& message, std::vector<std::string> notes = {})
      : std::runtime_error(format(where, message, notes)),
        where_(std::move(where)),
        message_(message),
        notes_(std::move(notes)) {}

  const SourceLoc& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::vector<std::string>& notes() const { return notes_; }

  static std::string format(const SourceLoc& where, const std::string& message,
                            const std::vector<std::string>& notes) {
    std::string s;
    if (!where.file.empty()) {
      s += where.file + ":";
      if (where.line > 0) {
        s += std::to_string(where.line) + ":";
        if (where.column > 0) s += std::to_string(where.column) + ":";
      }
      s += " ";
    }
    s += "error: " + message;
    for (const auto& n : notes) s += "\n  note: " + n;
    return s;
  }

 private:
  SourceLoc where_;
  std::string message_;
  std::vector<std::string> notes_;
};

}  // namespace bondsim::dae
