#include "geometry/collision/pair_query.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "geometry/collision/convex_penetration.h"
#include "geometry/collision/manifold.h"
#include "geometry/collision/mesh_box_contact.h"

namespace bondsim::geometry {

namespace {

// Enough for every triangle pair of two meshes resting on each other (FCL stops
// collecting at this count); the manifold keeps four of them.
constexpr std::size_t kMaxContacts = 100000;

// How far below GJK's distance the support-function gap may be and still be taken as
// the same minimum (script units, mm): GJK (tolerance kDistanceTolerance) was measured
// 8.8e-9 mm off on the pendulum apart, but 2.2e-6 mm off within 1e-6 mm of touching (a
// tilted cylinder on a box); another basin's gap differs by far more.
constexpr double kPolishAgreement = 1e-4;

struct ShapePairResult {
  double distance = std::numeric_limits<double>::infinity();
  ContactPoint nearest;                 // when distance > 0
  std::vector<ContactPoint> contacts;   // when distance <= 0
};

// The frame the FCL call is made in.  FCL 0.7's generic GJK/EPA contact returns its
// normal in the first shape's local frame, and its shape-triangle contact in the
// shape's: calling in the frame of the (first) primitive makes those frames the call's
// own, and the results are mapped back to the root frame afterwards.
Eigen::Isometry3d call_frame(const FclShape& a, const Eigen::Isometry3d& ta, const FclShape& b,
                             const Eigen::Isometry3d& tb) {
  if (!a.is_mesh) return ta;
  if (!b.is_mesh) return tb;
  return Eigen::Isometry3d::Identity();
}

// FCL 0.7 computes the contacts of these primitive pairs in closed form (box-box
// clips faces and gives up to 8 points with exact depths).  Every other primitive pair
// would go through its GJK/EPA, whose depth was measured wrong by up to 99% on the
// pendulum's cylinder against the ground block (0.03 mm for 2.09 mm), and whose libccd
// signed distance aborts the process on an assertion inside libfcl for some penetrating
// cylinders and cones on a box: those pairs take convex_contact (support functions).
bool closed_form_collide(const FclShape& a, const FclShape& b) {
  const auto ta = a.geometry->getNodeType();
  const auto tb = b.geometry->getNodeType();
  if (ta == fcl::GEOM_BOX && tb == fcl::GEOM_BOX) return true;
  auto sphere_with = [](fcl::NODE_TYPE s, fcl::NODE_TYPE o) {
    return s == fcl::GEOM_SPHERE && (o == fcl::GEOM_SPHERE || o == fcl::GEOM_BOX ||
                                     o == fcl::GEOM_CYLINDER || o == fcl::GEOM_CAPSULE);
  };
  return sphere_with(ta, tb) || sphere_with(tb, ta);
}

// FCL 0.7 (GST_INDEP) contact conventions, measured (tests/geometry/test_contact_pairs
// checks each path against hand geometry):
//   primitive-primitive: normal from o1 to o2; depth > 0 for the closed-form pairs
//     (box-box, sphere-box, ...), < 0 for the generic EPA; position midway between the
//     two surfaces;
//   mesh-primitive, either order: normal from the primitive towards the mesh, depth < 0,
//     position midway;
//   mesh-mesh: normal from o1 to o2, depth > 0, position a corner of the triangles'
//     intersection, taken as midway (so the witness points are within depth/2 along
//     the normal of the surfaces).
ContactPoint from_fcl_contact(const fcl::Contactd& c, const FclShape& a, const FclShape& b,
                              const Eigen::Isometry3d& frame) {
  Eigen::Vector3d n = frame.linear() * c.normal;
  if (a.is_mesh && !b.is_mesh) n = -n;
  const double norm = n.norm();
  if (norm > 0) n /= norm;
  const double depth = std::abs(c.penetration_depth);
  const Eigen::Vector3d mid = frame * c.pos;
  ContactPoint p;
  p.distance = -depth;
  p.normal = n;
  p.on_a = mid + 0.5 * depth * n;
  p.on_b = mid - 0.5 * depth * n;
  return p;
}

ShapePairResult query_shapes(const FclShape& a, const Eigen::Isometry3d& pose_a, const FclShape& b,
                             const Eigen::Isometry3d& pose_b) {
  const Eigen::Isometry3d ta = pose_a * a.local;
  const Eigen::Isometry3d tb = pose_b * b.local;
  const Eigen::Isometry3d frame = call_frame(a, ta, b, tb);
  const Eigen::Isometry3d inv = frame.inverse();
  const fcl::Transform3d fa(inv * ta);
  const fcl::Transform3d fb(inv * tb);

  ShapePairResult r;
  // A mesh against a box: the intersecting triangles first, exact (mesh_box_contact.h);
  // none, the distance proven by a face of the box when it can be; FCL's distance only
  // when neither answers (it gives no depth for a mesh).
  if (a.is_mesh != b.is_mesh) {
    const FclShape& mesh = a.is_mesh ? a : b;
    const FclShape& other = a.is_mesh ? b : a;
    const auto* box = std::get_if<BoxShape>(&other.exact);
    const auto* bvh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(mesh.geometry.get());
    if (box && bvh) {
      r.contacts = mesh_box_contacts(*bvh, a.is_mesh ? ta : tb, box->size, a.is_mesh ? tb : ta, a.is_mesh, true);
      if (!r.contacts.empty()) {
        r.distance = r.contacts.front().distance;
        for (const auto& c : r.contacts) r.distance = std::min(r.distance, c.distance);
        return r;
      }
      if (mesh_box_distance_by_face(*bvh, a.is_mesh ? ta : tb, box->size, a.is_mesh ? tb : ta, a.is_mesh,
                                    r.nearest)) {
        r.distance = r.nearest.distance;
        return r;
      }
    }
  }
  const bool by_support = !a.is_mesh && !b.is_mesh && !closed_form_collide(a, b);
  if (by_support) {
    // The support functions first: when their bounds prove the answer exact
    // (convex_penetration.h), nothing FCL's GJK could add; else GJK below, its normal
    // one more candidate.
    bool exact = false;
    const ContactPoint p = convex_contact(a.exact, ta, b.exact, tb, Eigen::Vector3d::Zero(), exact);
    if (exact) {
      r.distance = p.distance;
      if (p.distance > 0) r.nearest = p;
      else r.contacts.push_back(p);
      return r;
    }
  }
  fcl::DistanceRequestd dreq;
  dreq.enable_nearest_points = true;
  dreq.gjk_solver_type = fcl::GST_INDEP;
  dreq.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd dres;
  fcl::distance(a.geometry.get(), fa, b.geometry.get(), fb, dreq, dres);
  if (dres.min_distance > 0) {
    r.distance = dres.min_distance;
    r.nearest.distance = dres.min_distance;
    r.nearest.on_a = frame * dres.nearest_points[0];
    r.nearest.on_b = frame * dres.nearest_points[1];
    const Eigen::Vector3d d = r.nearest.on_b - r.nearest.on_a;
    if (d.norm() > 0) r.nearest.normal = d.normalized();
  }
  if (by_support) {
    // The support functions (convex_penetration.h), with GJK's normal as one more
    // candidate: exact to rounding on both sides of touching, and never above the true
    // signed distance, so taken unless GJK found the shapes farther apart by more than
    // its own error (another basin of the refinement; GJK's answer stands then).
    const ContactPoint exact = convex_contact(a.exact, ta, b.exact, tb,
                                              dres.min_distance > 0 ? r.nearest.normal
                                                                    : Eigen::Vector3d::Zero());
    if (dres.min_distance > 0 && exact.distance < dres.min_distance - kPolishAgreement) return r;
    r.distance = exact.distance;
    if (exact.distance > 0) r.nearest = exact;
    else r.contacts.push_back(exact);
    return r;
  }
  if (dres.min_distance > 0) return r;

  fcl::CollisionRequestd creq(kMaxContacts, true);
  creq.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd cres;
  fcl::collide(a.geometry.get(), fa, b.geometry.get(), fb, creq, cres);
  for (std::size_t i = 0; i < cres.numContacts(); ++i)
    r.contacts.push_back(from_fcl_contact(cres.getContact(i), a, b, frame));
  if (r.contacts.empty()) {
    // Touching with no overlap to report: one point at distance 0, the normal from A's
    // shape centre towards B's (the surfaces meet, their nearest points coincide).
    ContactPoint p;
    p.distance = 0;
    p.on_a = frame * dres.nearest_points[0];
    p.on_b = p.on_a;
    const Eigen::Vector3d d = tb.translation() - ta.translation();
    if (d.norm() > 0) p.normal = d.normalized();
    r.contacts.push_back(p);
  }
  r.distance = r.contacts.front().distance;
  for (const auto& c : r.contacts) r.distance = std::min(r.distance, c.distance);
  return r;
}

}  // namespace

std::vector<ContactPoint> query_contacts(const std::vector<FclShape>& a,
                                         const Eigen::Isometry3d& pose_a,
                                         const std::vector<FclShape>& b,
                                         const Eigen::Isometry3d& pose_b, double margin) {
  if (a.empty() || b.empty())
    throw std::invalid_argument("query_contacts: a body with no collision shapes");
  std::vector<ShapePairResult> results;
  results.reserve(a.size() * b.size());
  double least = std::numeric_limits<double>::infinity();
  std::size_t least_index = 0;
  for (const auto& sa : a)
    for (const auto& sb : b) {
      results.push_back(query_shapes(sa, pose_a, sb, pose_b));
      if (results.back().distance < least) {
        least = results.back().distance;
        least_index = results.size() - 1;
      }
    }
  if (least > 0 && least >= margin) return {results[least_index].nearest};

  std::vector<ContactPoint> candidates;
  for (const auto& r : results) {
    if (r.distance <= 0) candidates.insert(candidates.end(), r.contacts.begin(), r.contacts.end());
    else if (r.distance < margin) candidates.push_back(r.nearest);
  }
  return reduce_manifold(candidates);
}

}  // namespace bondsim::geometry
