#pragma once
// How deep a point lies inside a convex primitive, and how far it is from it, in the
// shape's own frame (CollisionShape's conventions: centred, axis z).  Bounds on the
// contact of two shapes, which convex_penetration.cpp certifies its candidates with:
//  - penetrating: to separate A from B every point of A must leave B, so the depth of
//    any point of A in B bounds the least separating translation from below;
//  - apart: the distance of any point of A from B bounds the distance from above.

#include <Eigen/Core>

#include "geometry/collision/collision_shape.h"

namespace bondsim::geometry {

// The distance from `x` to the surface of `shape` when x is inside it (>= 0), else a
// value <= 0 (not the distance outside: callers only use it as a bound inside).  Exact
// to rounding for box, sphere, cylinder, cone and convex polyhedron (its faces' planes);
// a mesh gives -infinity (no bound).
double point_depth(const ShapeGeometry& shape, const Eigen::Vector3d& x);

// The penetration depth of the segment p-q in the box (the least translation that takes
// it out), 0 when they do not overlap: exact, from the separating axes of a segment and
// a box.  A bound like point_depth's, for a shape of which p and q are points, and
// tighter: a long shape deep in a thin box is closer to the far face than to the face
// it entered by, but cannot leave through it.
double segment_depth(const BoxShape& box, const Eigen::Vector3d& p, const Eigen::Vector3d& q);

// The distance from `x` to `shape` when x is outside it, 0 inside: exact for box,
// sphere, cylinder and cone; for a convex polyhedron the distance to its nearest vertex
// (never below the true distance); a mesh gives +infinity (no bound).
double point_distance(const ShapeGeometry& shape, const Eigen::Vector3d& x);

}  // namespace bondsim::geometry
