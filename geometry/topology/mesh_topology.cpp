#include "geometry/topology/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>

namespace bondsim::geometry {
namespace {

std::string point_text(const geometry::TriangleSoup& soup, std::uint32_t v) {
  std::ostringstream s;
  s.precision(9);
  const auto& p = soup.positions[v];
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

std::string edge_text(const geometry::TriangleSoup& soup, std::uint32_t a, std::uint32_t b) {
  return "the edge from " + point_text(soup, a) + " to " + point_text(soup, b);
}

// One directed use of an edge by a triangle, keyed by the undirected edge.
struct EdgeUse {
  std::uint32_t lo, hi;   // lo < hi
  bool forward;           // the triangle runs lo -> hi
  std::size_t triangle;
  bool operator<(const EdgeUse& o) const {
    return std::tie(lo, hi, triangle, forward) < std::tie(o.lo, o.hi, o.triangle, o.forward);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<Shell> closed_shells(const geometry::TriangleSoup& soup) {
  const auto& tris = soup.triangles;
  if (tris.empty()) throw MeshError(soup.source, "no triangles, expected a closed surface");
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[t][static_cast<std::size_t>(k)];
      const std::uint32_t b = tris[t][static_cast<std::size_t>((k + 1) % 3)];
      if (a >= soup.positions.size() || b >= soup.positions.size()) {
        throw MeshError(soup.source, "triangle " + std::to_string(t) + " refers to a vertex beyond the " +
                                         std::to_string(soup.positions.size()) +
                                         " positions, expected valid indices");
      }
      if (a == b) {
        throw MeshError(soup.source, "triangle " + std::to_string(t) + " uses the vertex " +
                                         point_text(soup, a) +
                                         " twice, expected three distinct corners");
      }
      uses.push_back({std::min(a, b), std::max(a, b), a < b, t});
    }
  }
  std::sort(uses.begin(), uses.end());

  std::vector<std::size_t> parent(tris.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const std::size_t count = j - i;
    const std::string edge = edge_text(soup, uses[i].lo, uses[i].hi);
    if (count == 1) {
      throw MeshError(soup.source, "open mesh: " + edge + " belongs to one triangle (" +
                                       std::to_string(uses[i].triangle) +
                                       "), expected every edge shared by exactly two triangles");
    }
    if (count > 2) {
      throw MeshError(soup.source, "non-manifold mesh: " + edge + " belongs to " +
                                       std::to_string(count) +
                                       " triangles, expected every edge shared by exactly two triangles");
    }
    if (uses[i].forward == uses[i + 1].forward) {
      throw MeshError(soup.source, "inconsistently oriented mesh: triangles " +
                                       std::to_string(uses[i].triangle) + " and " +
                                       std::to_string(uses[i + 1].triangle) + " both run along " +
                                       edge + " the same way, expected opposite directions");
    }
    const std::size_t ra = find_root(parent, uses[i].triangle);
    const std::size_t rb = find_root(parent, uses[i + 1].triangle);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    i = j;
  }

  std::vector<Shell> shells;
  std::vector<std::size_t> shell_of_root(tris.size(), SIZE_MAX);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const std::size_t r = find_root(parent, t);
    if (shell_of_root[r] == SIZE_MAX) {
      shell_of_root[r] = shells.size();
      shells.emplace_back();
    }
    shells[shell_of_root[r]].triangles.push_back(t);
  }
  return shells;
}

}  // namespace bondsim::geometry
