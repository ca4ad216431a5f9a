#pragma once
// Support points of the convex primitives, exact: the point of the shape farthest along a
// direction d, in the shape's own frame (CollisionShape's conventions: centred, axis z).
// Where the farthest set is a face or an edge, any of its points is returned (the same
// one for the same d).  d need not be unit; d = 0 gives a point of the shape.

#include <Eigen/Core>

#include "geometry/collision/collision_shape.h"

namespace bondsim::geometry {

// True for the shapes support_point handles: box, sphere, cylinder, cone, convex.
bool has_support(const ShapeGeometry& shape);

// Throws std::invalid_argument for a mesh (not convex).
Eigen::Vector3d support_point(const ShapeGeometry& shape, const Eigen::Vector3d& d);

}  // namespace bondsim::geometry
