#pragma once
// Simple planar polygons: validation and triangulation by ear clipping, for the caps of
// the polygon prism.  O(n^2) for n corners, which is nothing at script sizes.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace bondsim::visual {

// Twice the signed area: > 0 for counter-clockwise corners.
double signed_area2(const std::vector<Eigen::Vector2d>& polygon);

// Throws std::invalid_argument with a readable reason ("corners 2 and 3 coincide",
// "edges 1-2 and 3-4 cross", "zero area") unless the polygon is simple with area.
// Corners are numbered from 1 in messages, as a user counts them.
void check_simple_polygon(const std::vector<Eigen::Vector2d>& polygon);

// Triangles (indices into polygon) covering a simple counter-clockwise polygon, each
// counter-clockwise.  Precondition: check_simple_polygon passed and the order is CCW.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace bondsim::visual
