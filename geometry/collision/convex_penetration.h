#pragma once
// The contact of two convex primitives (box, sphere, cylinder, cone, convex polyhedron)
// from their support functions: exact to rounding, no GJK or EPA.
//
// The overlap of A and B along a unit direction n (from A towards B) is
//   f(n) = h_A(n) + h_B(-n),   h the support function, h_A(n) = max over A of n . x;
// it is the support function of the Minkowski difference A - B.  Moving A back by f(n)
// along -n makes the two touch, so the penetration depth is min over n of f(n) (> 0 when
// they overlap), and when they are apart -min f is their distance (the widest gap along a
// separating axis).  The minimiser is searched for among the pair's separating-axis
// candidates (each shape's face normals, both signs, and the cross products of their edge
// directions, plus the line between the shape centres), then the best few are refined by
// a projected-gradient descent on the unit sphere (the gradient of f at n is the support
// point of A - B), with a backtracking line search, to 1e-12 in angle; the least f wins.
// For a face against a vertex, an edge or a rim, the face normal is the exact minimiser
// and comes out to rounding.
//
// The result follows pair_query.h's convention: distance = -f, normal n from A to B,
// on_a the deepest point of A (inside B), on_b = on_a - depth * normal; when the best
// direction is a face normal of A (its support there is the whole face), B's support
// point is taken and on_a derived from it instead.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/collision/collision_shape.h"
#include "geometry/collision/contact_point.h"

namespace bondsim::geometry {

// The poses place each shape's own frame in a common frame, which the result is in.
// `hint`, when not zero, is one more candidate direction (from A towards B; another
// solver's normal).  Throws std::invalid_argument for a mesh.
ContactPoint convex_contact(const ShapeGeometry& a, const Eigen::Isometry3d& pose_a,
                            const ShapeGeometry& b, const Eigen::Isometry3d& pose_b,
                            const Eigen::Vector3d& hint = Eigen::Vector3d::Zero());

// The same, and `certified_exact` says whether the answer is proven exact to rounding by
// bounds alone (point_depth.h: a point of one shape as deep in the other as the depth
// found, or as near as the distance found; or two polytopes penetrating), whatever
// another solver would say.  False means the answer came from the local refinement.
ContactPoint convex_contact(const ShapeGeometry& a, const Eigen::Isometry3d& pose_a,
                            const ShapeGeometry& b, const Eigen::Isometry3d& pose_b,
                            const Eigen::Vector3d& hint, bool& certified_exact);

}  // namespace bondsim::geometry
