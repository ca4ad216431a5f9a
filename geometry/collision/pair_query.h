#pragma once
// The contact query between two bodies, each a set of FCL shapes fixed in its body
// frame, at given body poses: signed distance, witness points and the normal from A to
// B, all in the frame the poses are given in (the scene's root frame) and its units.
//
// Every shape of A is queried against every shape of B:
//   - separated (FCL distance > 0): the nearest points, normal along them;
//   - penetrating or touching (distance <= 0; FCL's mesh distance gives -1 or 0 there,
//     with no depth): FCL collide with contacts, each point's distance = -depth, for
//     meshes and for the primitive pairs FCL solves in closed form (box-box,
//     sphere-box, sphere-sphere, sphere-cylinder); FCL's libccd signed distance (one
//     point, exact depth and witness points) for the other primitive pairs.
// FCL 0.7's conventions differ by path (see pair_query.cpp); this file turns them into
// one: depth >= 0, normal from A to B in the root frame, on_a the deepest point of A
// (inside B), on_b the deepest point of B, on_b = on_a - depth * normal.
//
// The result: when the least distance is >= margin and > 0, exactly one point (the
// nearest); otherwise the points of every shape pair that penetrates, plus the nearest
// points of every pair closer than the margin, reduced to a manifold of at most four
// (manifold.h).

#include <vector>

#include <Eigen/Geometry>

#include "geometry/collision/contact_point.h"
#include "geometry/collision/fcl_shape.h"

namespace bondsim::geometry {

// The solver settings of every query: FCL's own GJK/EPA (GST_INDEP) with a distance
// tolerance of 1e-9 (libccd's default solver, at its default 1e-6, was 1.2e-6 mm off
// near contact on the pendulum scene; GST_INDEP at 1e-9 was 2e-11 mm off).
constexpr double kDistanceTolerance = 1e-9;

// Throws std::invalid_argument when either side has no shapes.
std::vector<ContactPoint> query_contacts(const std::vector<FclShape>& a,
                                         const Eigen::Isometry3d& pose_a,
                                         const std::vector<FclShape>& b,
                                         const Eigen::Isometry3d& pose_b, double margin);

}  // namespace bondsim::geometry
