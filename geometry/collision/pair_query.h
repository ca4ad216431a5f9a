#pragma once
// The contact query between two bodies, each a set of FCL shapes fixed in its body
// frame, at given body poses: signed distance, witness points and the normal from A to
// B, all in the frame the poses are given in (the scene's root frame) and its units.
//
// Every shape of A is queried against every shape of B:
//   - a mesh against a box: the mesh's triangles that meet the box, each with its exact
//     depth (mesh_box_contact.h); none, the distance proven by a face of the box when it
//     can be; else as below;
//   - separated (FCL distance > 0): the nearest points, normal along them;
//   - the primitive pairs FCL solves in closed form (box-box, sphere-box, sphere-sphere,
//     sphere-cylinder), penetrating or touching (FCL distance <= 0): FCL collide with
//     contacts, each point's distance = -depth; meshes likewise (FCL's mesh distance
//     gives -1 or 0 there, with no depth);
//   - every other primitive pair (a cylinder, cone or convex shape against a box,
//     cylinder, cone or convex), on both sides of touching: one point from the support
//     functions (convex_penetration.h), exact to rounding: taken at once when their
//     bounds certify it, else with GJK's normal as one more candidate when apart (GJK's
//     answer stands if it is farther apart by more than its error: the support-function
//     gap is never above the true distance).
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

// The solver settings of every distance query: FCL's own GJK (GST_INDEP) with a
// distance tolerance of 1e-9.  On the pendulum's rod against its ground block, 1000
// poses 1e-4 to 10 mm apart, FCL's default libccd solver was 1.2e-6 mm off (at
// tolerance 1e-6 or 1e-9) and GST_INDEP 2.2e-11 mm.
constexpr double kDistanceTolerance = 1e-9;

// Throws std::invalid_argument when either side has no shapes.
std::vector<ContactPoint> query_contacts(const std::vector<FclShape>& a,
                                         const Eigen::Isometry3d& pose_a,
                                         const std::vector<FclShape>& b,
                                         const Eigen::Isometry3d& pose_b, double margin);

}  // namespace bondsim::geometry
