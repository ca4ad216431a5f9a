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
    moving.center = scene.system * scene.joints[0].offset.translation();
    double chain = 0.0;  // |t_2| + ... + |t_k| plus prismatic travel up to joint k
    for (std::size_t k = 1; k < scene.bodies.size() && k <= scene.joints.size(); ++k) {
      const Joint& joint = scene.joints[k - 1];
      if (k >= 2) chain += joint.offset.translation().norm();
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
        for (const Eigen::Vector3f& p : mesh.positions) reach = std::max(reach, p.cast<double>().norm());
      moving.radius = std::max(moving.radius, chain + reach);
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
