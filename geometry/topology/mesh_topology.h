#pragma once
// Is a triangle soup the boundary of a solid?  The divergence theorem turns surface
// integrals into volume integrals only for a closed, consistently oriented surface:
// every edge must be shared by exactly two triangles that run along it in opposite
// directions.  This file checks that, and splits the surface into its shells
// (connected components through shared edges).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::geometry {

// A mesh that cannot bound a solid.  what() is "SOURCE: error: <found>, expected <what>".
class MeshError : public std::runtime_error {
 public:
  MeshError(const std::string& source, const std::string& message)
      : std::runtime_error((source.empty() ? std::string("mesh") : source) + ": error: " +
                           message) {}
};

struct Shell {
  std::vector<std::size_t> triangles;  // indices into TriangleSoup::triangles
};

// Throws MeshError naming the first offending edge (its two corner positions) when an
// edge has one triangle (an open mesh), more than two (non-manifold), two running the
// same way (inconsistent orientation), or a triangle repeats a vertex (degenerate).
// Returns the shells, ordered by their lowest triangle index.
std::vector<Shell> closed_shells(const geometry::TriangleSoup& soup);

}  // namespace bondsim::geometry
