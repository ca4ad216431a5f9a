#pragma once
// The contacts of a triangle mesh penetrating a box, exact: FCL's bounding-volume
// hierarchy of the mesh (fcl_shape.h) is walked down to the triangles whose oriented
// boxes meet the box, and each triangle is tested against the box on the separating
// axes of two polytopes (the box's three face normals, the triangle's normal, the nine
// cross products of their edges), which hold the exact least separating translation:
// a triangle meets the box when it overlaps it along every axis, and its penetration
// depth is the least overlap.  This replaces FCL's collide for the pair, whose
// per-triangle EPA was the time of a mesh query (and is approximate).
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
std::vector<ContactPoint> mesh_box_contacts(const fcl::BVHModel<fcl::OBBRSSd>& mesh,
                                            const Eigen::Isometry3d& mesh_pose,
                                            const Eigen::Vector3d& box_size,
                                            const Eigen::Isometry3d& box_pose, bool mesh_is_a);

}  // namespace bondsim::geometry
