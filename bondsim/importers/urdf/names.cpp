#include "bondsim/importers/urdf/names.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace bondsim::importers::urdf {

std::string identifier(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) != 0 || c == '_') && u < 128 ? c : '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0])) != 0) out = "_" + out;
  return out;
}

Namer::Namer() {
  // Statement words and element kinds of the modelling language, t and pi, and the
  // statement keywords of the scene language (case-insensitive there: both cases).
  for (const char* word : {"parameter", "port", "input", "signal", "hold", "variable", "state", "equation",
                           "output", "bond", "annotate", "ipc", "run", "import", "component", "model", "t", "pi",
                           "Se", "Sf", "I", "C", "R", "TF", "GY", "MTF", "MGY", "and", "or", "not", "Project",
                           "Robot", "Joint", "cube", "cylinder", "sphere", "cone", "prism", "module", "Part", "Set",
                           "Render", "Probe", "Contact"}) {
    used_.insert(word);
  }
}

std::string Namer::unique(const std::string& text) {
  const std::string base = identifier(text);
  std::string name = base;
  for (int k = 2; taken(name); ++k) name = base + "_" + std::to_string(k);
  used_.insert(name);
  return name;
}

std::string number(double value) {
  if (value == 0.0) return "0";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string s(buffer, ec == std::errc() ? end : buffer);
  // The languages read "1e-05" but not a bare exponent form without digits before it;
  // to_chars always writes a digit first, so nothing to mend.
  return s;
}

}  // namespace bondsim::importers::urdf
