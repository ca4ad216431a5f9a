#pragma once
// Small closed meshes built by hand for the mass-properties tests, independent of the
// part generator: an axis-aligned box and a regular n-gon prism along z.

#include <cmath>
#include <cstdint>
#include <numbers>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::testing {

// Box [0, a] x [0, b] x [0, c], outward, 8 shared corners.
inline geometry::TriangleSoup box_mesh(double a, double b, double c) {
  geometry::TriangleSoup s;
  s.source = "box";
  s.positions = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0},
                 {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return s;
}

// Regular n-gon prism: corners on the circle of radius r about the z axis, z in [0, h];
// caps as fans from their centre points (so every corner is on an edge pair).
inline geometry::TriangleSoup prism_mesh(int n, double r, double h) {
  geometry::TriangleSoup s;
  s.source = "prism";
  const auto un = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 0; i < un; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    s.positions.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    s.positions.emplace_back(r * std::cos(a), r * std::sin(a), h);
  }
  const std::uint32_t bottom = 2 * un, top = 2 * un + 1;
  s.positions.emplace_back(0.0, 0.0, 0.0);
  s.positions.emplace_back(0.0, 0.0, h);
  for (std::uint32_t i = 0; i < un; ++i) {
    const std::uint32_t j = (i + 1) % un;
    const std::uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    s.triangles.push_back({b0, b1, t1});
    s.triangles.push_back({b0, t1, t0});
    s.triangles.push_back({top, t0, t1});
    s.triangles.push_back({bottom, b1, b0});
  }
  return s;
}

}  // namespace bondsim::testing
