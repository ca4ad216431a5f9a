#pragma once
// Names in the generated files.  URDF names are any text; the modelling language wants
// identifiers ([A-Za-z_][A-Za-z0-9_]*) and the scene language names of letters, digits
// and '_' (without '#').  Every other character becomes '_', a leading digit gets a '_'
// in front, and a name already taken (or a word of either language) gets _2, _3, ...

#include <set>
#include <string>

namespace bondsim::importers::urdf {

std::string identifier(const std::string& text);

class Namer {
 public:
  Namer();
  // `text` made an identifier, unique among the names given out and reserved so far.
  std::string unique(const std::string& text);
  void reserve(const std::string& name) { used_.insert(name); }
  bool taken(const std::string& name) const { return used_.count(name) > 0; }

 private:
  std::set<std::string> used_;
};

// Numbers in the generated text: shortest round-trip form ("%.17g" precision).
std::string number(double value);

}  // namespace bondsim::importers::urdf
