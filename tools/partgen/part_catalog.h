#pragma once
// Every part the project ships in models/parts/, by the name scene scripts use for it
// (the file is NAME.stl).

#include <string>
#include <vector>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::partgen {

struct PartSpec {
  std::string name;                   // as in the scripts, e.g. "Base"
  std::string summary;                // one line for --list and the docs
  geometry::TriangleSoup (*build)();  // builds the closed mesh, in millimetres
};

const std::vector<PartSpec>& part_catalog();

}  // namespace bondsim::partgen
