#pragma once
// The contact of a triangle mesh with a convex primitive (sphere, cylinder, cone, convex
// polyhedron, box): FCL's bounding-volume hierarchy of the mesh (fcl_shape.h) picks the
// triangles, the support functions (convex_penetration.h) answer for each, exact to
// rounding, in the convention of pair_query.h:
//   - FCL's collide, without contact data, gives the triangles that meet the primitive;
//     each one's contact with the primitive (a triangle is a flat convex polyhedron) is
//     a point, distance -depth;
//   - none: FCL's distance gives the nearest triangle, and its distance and witness
//     points are that triangle's against the primitive, GJK's direction one more
//     candidate (GJK's answer stands if it is farther apart by more than its error, as
//     for two primitives: a vertex nearest to a box's edge lies along no separating axis).
// FCL's depths and points are not used as they come: its sphere-triangle distance (FCL 0.7) returns the
// sphere's nearest point in the sphere's frame and the triangle's in the mesh's, while
// the other shapes' come in the call's frame (mapped here accordingly); and where a triangle meets the sphere it
// leaves the distance unset (penetrating spheres came back at 6.9e-310 mm, apart), so
// the distance is asked only once collide has found no triangle meeting the primitive.

#include <vector>

#include <Eigen/Geometry>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "geometry/collision/collision_shape.h"
#include "geometry/collision/contact_point.h"

namespace bondsim::geometry {

// `mesh_pose` and `primitive_pose` place the mesh's and the primitive's own frames in a
// common frame, which the result is in; `primitive_fcl` is `primitive` as FCL holds it.
// With `mesh_is_a` the mesh is side A (normals from the mesh towards the primitive).
// With `known_apart` (the caller has proven that no triangle meets the primitive) the
// collide pass is skipped.  Returns true and fills `contacts` (one point per triangle,
// each at distance <= 0) when the two touch or penetrate; else false, `nearest` the
// nearest pair (distance > 0).  Throws std::invalid_argument for a mesh as `primitive`.
bool mesh_convex_contact(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& mesh_pose,
                         const fcl::CollisionGeometryd& primitive_fcl, const ShapeGeometry& primitive,
                         const Eigen::Isometry3d& primitive_pose, bool mesh_is_a, bool known_apart,
                         std::vector<ContactPoint>& contacts, ContactPoint& nearest);

}  // namespace bondsim::geometry
