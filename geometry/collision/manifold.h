#pragma once
// Reducing the contact points of a pair to a manifold of at most four: the deepest
// point first (the one a contact force needs most), then the point farthest from it,
// then the one that spans the largest triangle with those two, then the one that adds
// the most area to that triangle.  A box resting flat on a face gives its four
// corners; points that coincide are given once.

#include <cstddef>
#include <vector>

#include "geometry/collision/contact_point.h"

namespace bondsim::geometry {

// Keeps at most min(`max_points`, 4) of `points` (at least one when `points` is not empty), the
// deepest (least distance) first.
std::vector<ContactPoint> reduce_manifold(const std::vector<ContactPoint>& points,
                                          std::size_t max_points = 4);

}  // namespace bondsim::geometry
