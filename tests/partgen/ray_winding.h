#pragma once
// An independent look inside a triangle soup: rays parallel to a coordinate axis on a
// grid over the soup's bounding box, each crossing counted with its sign (entering
// through an outward face that looks against the ray: +1, leaving: -1).  Along a ray
// the running sum is the winding number, exact between crossings: 1 inside one
// solid, 2 where two solids overlap, negative where a shell faces inward.  Summing the
// inside lengths over the grid estimates the volume by the midpoint rule, without the
// divergence theorem.

#include <cstddef>

#include <Eigen/Core>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::testing {

struct RayCensus {
  std::size_t rays = 0;
  double inside_volume = 0.0;        // sum of (length with winding >= 1) * cell area
  double longest_overlap = 0.0;      // longest stretch with winding >= 2
  double longest_negative = 0.0;     // longest stretch with winding < 0
  bool ends_outside = true;          // every ray ends at winding 0
};

// `axis` 0, 1, 2 for rays along x, y, z; cells x cells rays over the bounding box.
RayCensus cast_rays(const geometry::TriangleSoup& soup, int axis, int cells);

// Winding number of a point (a ray along +z from the point to infinity, counted from
// the far end): 1 inside a solid, 0 outside.
int winding_at(const geometry::TriangleSoup& soup, const Eigen::Vector3d& p);

}  // namespace bondsim::testing
