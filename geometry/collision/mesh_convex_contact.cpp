#include "geometry/collision/mesh_convex_contact.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "geometry/collision/convex_penetration.h"
#include "geometry/collision/pair_query.h"

namespace bondsim::geometry {

namespace {

// Enough for every triangle of a mesh resting on or sunk into a primitive (FCL stops
// collecting at this count); the manifold keeps four of them.
constexpr std::size_t kMaxTriangles = 100000;

// The contact of triangle `index` of the mesh (vertices mapped into the common frame)
// with the primitive, A and B in the caller's order.
ContactPoint triangle_contact(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& mesh_pose,
                              int index, const ShapeGeometry& primitive,
                              const Eigen::Isometry3d& primitive_pose, bool mesh_is_a,
                              const Eigen::Vector3d& hint = Eigen::Vector3d::Zero()) {
  if (index < 0 || index >= mesh.num_tris)
    throw std::logic_error("mesh_convex_contact: FCL gave triangle " + std::to_string(index) +
                           ", expected 0 .. " + std::to_string(mesh.num_tris - 1));
  const fcl::Triangle& t = mesh.tri_indices[index];
  ConvexShape triangle;
  for (int k = 0; k < 3; ++k) triangle.vertices.push_back(mesh_pose * mesh.vertices[t[k]]);
  triangle.faces = {{0, 1, 2}};
  const ShapeGeometry tri{std::move(triangle)};
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  return mesh_is_a ? convex_contact(tri, identity, primitive, primitive_pose, hint)
                   : convex_contact(primitive, primitive_pose, tri, identity, hint);
}

}  // namespace

bool mesh_convex_contact(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& mesh_pose,
                         const fcl::CollisionGeometryd& primitive_fcl, const ShapeGeometry& primitive,
                         const Eigen::Isometry3d& primitive_pose, bool mesh_is_a, bool known_apart,
                         std::vector<ContactPoint>& contacts, ContactPoint& nearest) {
  if (std::holds_alternative<MeshShape>(primitive))
    throw std::invalid_argument("mesh_convex_contact: a triangle mesh, expected a convex primitive");
  // FCL is called in the primitive's frame, the mesh always first (so b1 is a triangle).
  const fcl::Transform3d mesh_in_primitive(primitive_pose.inverse() * mesh_pose);
  const fcl::Transform3d primitive_in_primitive = fcl::Transform3d::Identity();

  contacts.clear();
  double least = std::numeric_limits<double>::infinity();
  if (!known_apart) {
    fcl::CollisionRequestd creq(kMaxTriangles, false);
    creq.gjk_solver_type = fcl::GST_INDEP;
    fcl::CollisionResultd cres;
    fcl::collide(&mesh, mesh_in_primitive, &primitive_fcl, primitive_in_primitive, creq, cres);
    // FCL's intersection tests (GJK for the curved shapes) may count a triangle that
    // only grazes the primitive: its exact answer is then a small positive distance,
    // kept as the nearest pair should no triangle reach <= 0.
    for (std::size_t i = 0; i < cres.numContacts(); ++i) {
      const ContactPoint p =
          triangle_contact(mesh, mesh_pose, static_cast<int>(cres.getContact(i).b1), primitive, primitive_pose, mesh_is_a);
      if (p.distance <= 0) contacts.push_back(p);
      else if (p.distance < least) {
        least = p.distance;
        nearest = p;
      }
    }
    if (!contacts.empty()) return true;
    if (least < std::numeric_limits<double>::infinity()) return false;
  }

  fcl::DistanceRequestd dreq;
  dreq.enable_nearest_points = true;
  dreq.gjk_solver_type = fcl::GST_INDEP;
  dreq.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd dres;
  fcl::distance(&mesh, mesh_in_primitive, &primitive_fcl, primitive_in_primitive, dreq, dres);
  // FCL's nearest points (the triangle's first) in the common frame: GJK gives both in
  // the call's frame, the sphere-triangle distance the triangle's in the mesh's own.
  Eigen::Vector3d on_mesh = dres.nearest_points[0];
  if (std::holds_alternative<SphereShape>(primitive)) on_mesh = mesh_in_primitive * on_mesh;
  on_mesh = primitive_pose * on_mesh;
  const Eigen::Vector3d on_primitive = primitive_pose * dres.nearest_points[1];
  // The support functions with GJK's direction as one more candidate; their gap is
  // never above the true distance, and a polytope's vertex nearest to an edge lies along
  // no separating axis, so GJK's answer stands when it is farther apart by more than its
  // error (as for two primitives, pair_query.cpp).
  nearest = triangle_contact(mesh, mesh_pose, static_cast<int>(dres.b1), primitive, primitive_pose, mesh_is_a,
                             mesh_is_a ? on_primitive - on_mesh : on_mesh - on_primitive);
  if (dres.min_distance > 0 && nearest.distance < dres.min_distance - kPolishAgreement) {
    nearest.distance = dres.min_distance;
    nearest.on_a = mesh_is_a ? on_mesh : on_primitive;
    nearest.on_b = mesh_is_a ? on_primitive : on_mesh;
    nearest.normal = (nearest.on_b - nearest.on_a).normalized();
  }
  if (nearest.distance > 0) return false;
  // Touching to rounding where collide saw no overlap.
  contacts.push_back(nearest);
  return true;
}

}  // namespace bondsim::geometry
