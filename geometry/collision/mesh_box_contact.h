#pragma once
// The contacts of a triangle mesh penetrating a box, exact: FCL's bounding-volume
// hierarchy of the mesh (fcl_shape.h) is walked down to the triangles whose nodes'
// oriented boxes reach the box along its axes (a node inside the box along all three
// takes its triangles untested), and each triangle is tested against the box on the
// separating axes of two polytopes (the box's three face normals, the triangle's normal,
// the nine cross products of their edges), which hold the exact least separating
// translation: a triangle meets the box when it overlaps it along every axis, and its
// penetration depth is the least overlap.  This replaces FCL's collide for the pair,
// whose per-triangle EPA was the time of a mesh query (and is approximate).
//
// One point per intersecting triangle, in the convention of pair_query.h: distance =
// -depth, normal the axis from A towards B, on_a A's deepest point along it (B's point
// moved by the depth when the axis is a face normal of A), on_b = on_a - depth * normal;
// as convex_contact would give for the triangle and the box.

#include <vector>

#include <Eigen/Geometry>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "geometry/collision/contact_point.h"

namespace bondsim::geometry {

// `mesh_pose` and `box_pose` place the mesh's and the centred box's own frames in a
// common frame, which the result is in; `box_size` holds the full edge lengths.  With
// `mesh_is_a` the mesh is side A (normals from the mesh towards the box), else side B.
// With `distinct`, a contact equal to one already given is left out: where a face of the
// box decides, a triangle's point is its deepest vertex moved to that face, the same for
// the (about six) triangles around a vertex.  Equal points change neither the least
// distance nor the manifold (manifold.h: of equal points the first is taken), so the
// contact query asks for this.
std::vector<ContactPoint> mesh_box_contacts(const fcl::BVHModel<fcl::OBBRSSd>& mesh,
                                            const Eigen::Isometry3d& mesh_pose,
                                            const Eigen::Vector3d& box_size,
                                            const Eigen::Isometry3d& box_pose, bool mesh_is_a,
                                            bool distinct = false);

// The distance of a mesh apart from a box, when a face of the box proves it: the plane
// of that face bounds the box, so the mesh's least height above the plane (reached at a
// vertex: found by a branch and bound down the hierarchy, each node bounded by its
// oriented box) is a lower bound on the distance, and that vertex's distance from the box
// an upper bound; they agree when the vertex lies over the face (a link above the
// ground).  The face is the one the mesh's root box lies farthest out of.  Fills `out`
// (the vertex, its foot on the face, the face's normal turned from A to B) and returns
// true when both bounds agree to rounding and the gap is positive; else false (the
// caller asks FCL's distance).
bool mesh_box_distance_by_face(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& mesh_pose,
                               const Eigen::Vector3d& box_size, const Eigen::Isometry3d& box_pose,
                               bool mesh_is_a, ContactPoint& out);

}  // namespace bondsim::geometry
