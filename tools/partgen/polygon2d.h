#pragma once
// Plane polygons for the part generator: the profiles that solid_builder extrudes.
// A Polygon is a simple closed loop of distinct points (no repeated closing point).

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace bondsim::partgen {

using Polygon = std::vector<Eigen::Vector2d>;

// The signed area (> 0 for counter-clockwise loops).
double signed_area(const Polygon& p);

// Points on a circular arc from angle `from` to `to` (radians, either direction),
// `segments` chords, both end points included.
Polygon arc(const Eigen::Vector2d& centre, double radius, double from, double to, int segments);

// A regular n-gon inscribed in the circle, first corner at angle `phase`, CCW.
Polygon regular_polygon(const Eigen::Vector2d& centre, double radius, int n, double phase = 0.0);

// The convex hull of the points, counter-clockwise, without collinear points
// (Andrew's monotone chain).
Polygon convex_hull(std::vector<Eigen::Vector2d> points);

// Triangles covering a simple polygon (ear clipping), as index triples into p, each
// counter-clockwise when p is.  Throws std::invalid_argument for fewer than three
// points or a loop that is not simple.
std::vector<std::array<std::size_t, 3>> triangulate(const Polygon& p);

}  // namespace bondsim::partgen
