#include "visual/serve/workspace_bounds.h"

#include <algorithm>
#include <cmath>

namespace bondsim::visual {

Sphere enclosing_sphere(const Sphere& a, const Sphere& b) {
  const Eigen::Vector3d d = b.center - a.center;
  const double dist = d.norm();
  if (dist + b.radius <= a.radius) return a;
  if (dist + a.radius <= b.radius) return b;
  const double radius = 0.5 * (dist + a.radius + b.radius);
  return Sphere{a.center + (radius - a.radius) / dist * d, radius};
}

WorkspaceBounds reachable_workspace(const Scene& scene) {
  WorkspaceBounds out;
  // The fixed base, in the viewer frame.
  Eigen::AlignedBox3d base;
  if (!scene.bodies.empty() && scene.bodies[0].rendered)
    for (const Mesh& mesh : scene.bodies[0].meshes)
      for (const Eigen::Vector3f& p : mesh.positions) base.extend(scene.system * p.cast<double>());

  Sphere moving{Eigen::Vector3d::Zero(), 0.0};
  bool any_moving = false;
  if (!scene.joints.empty()) {
    // Frame 1 coordinates (joint 1's frame before its motion).  A revolute joint 1 turns
    // everything after it about its axis, which keeps each point's distance from any
    // point c on the axis: so the centre is the axis point nearest joint 2's origin.
    const Joint& first = scene.joints[0];
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (first.type == JointType::Revolute && scene.joints.size() >= 2) {
      const Eigen::Vector3d t2 = scene.joints[1].offset.translation();
      c = t2.dot(first.axis) * first.axis;
    }
    moving.center = scene.system * (first.offset * c);
    double chain = 0.0;  // bound on |origin of frame k - c| (plus prismatic travel)
    for (std::size_t k = 1; k < scene.bodies.size() && k <= scene.joints.size(); ++k) {
      const Joint& joint = scene.joints[k - 1];
      if (k == 2) chain += (joint.offset.translation() - c).norm();
      if (k >= 3) chain += joint.offset.translation().norm();
      if (joint.type == JointType::Prismatic) {
        if (joint.limit > 0.0)
          chain += joint.limit;
        else
          out.warnings.push_back("joint " + std::to_string(joint.index) +
                                 " is prismatic without a `maximum`: the camera frames it at zero travel "
                                 "(use --distance and --target for a wider view)");
      }
      const Body& body = scene.bodies[k];
      if (!body.rendered) continue;
      double reach = 0.0;
      for (const Mesh& mesh : body.meshes)
        for (const Eigen::Vector3f& p : mesh.positions) {
          // Body 1's own points are measured from c itself (joint 1's motion keeps that
          // distance); later bodies' from their frame's origin.
          const Eigen::Vector3d v = p.cast<double>();
          reach = std::max(reach, k == 1 ? (v - c).norm() + chain : v.norm());
        }
      moving.radius = std::max(moving.radius, k == 1 ? reach : chain + reach);
      any_moving = true;
    }
  }
  if (any_moving && !base.isEmpty())
    out.sphere = enclosing_sphere(bounding_sphere(base), moving);
  else if (any_moving)
    out.sphere = moving;
  else
    out.sphere = bounding_sphere(base);  // a unit sphere for an empty scene
  if (!(out.sphere.radius > 0.0)) out.sphere.radius = 1.0;
  return out;
}

}  // namespace bondsim::visual
