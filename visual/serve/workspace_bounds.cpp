#include "visual/serve/workspace_bounds.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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

  const std::size_t n = scene.bodies.empty() ? 0 : std::min(scene.joints.size(), scene.bodies.size() - 1);
  // Per body k >= 1: the joint r on the base whose branch holds it, the centre c of that
  // branch (in r's frame before its motion) and the bound on |origin of frame k - c|
  // (plus prismatic travel) along the path.
  std::vector<std::size_t> root(n + 1, 0);
  std::vector<Eigen::Vector3d> centre(n + 1, Eigen::Vector3d::Zero());
  std::vector<double> chain(n + 1, 0.0);
  std::vector<Sphere> branch(n + 1, Sphere{Eigen::Vector3d::Zero(), 0.0});
  std::vector<bool> branch_moving(n + 1, false);
  for (std::size_t k = 1; k <= n; ++k) {
    const Joint& joint = scene.joints[k - 1];
    if (joint.parent < 0 || static_cast<std::size_t>(joint.parent) >= k)
      throw std::invalid_argument("joint " + std::to_string(k) + " hangs on body " +
                                  std::to_string(joint.parent) + ", expected an earlier body");
    const auto m = static_cast<std::size_t>(joint.parent);
    if (m == 0) {
      root[k] = k;
      // The first child joint of k fixes the centre on k's axis.
      for (std::size_t a = k + 1; a <= n; ++a)
        if (static_cast<std::size_t>(scene.joints[a - 1].parent) == k) {
          if (joint.type == JointType::Revolute)
            centre[k] = scene.joints[a - 1].offset.translation().dot(joint.axis) * joint.axis;
          break;
        }
      branch[k].center = scene.system * (joint.offset * centre[k]);
    } else {
      root[k] = root[m];
      const Eigen::Vector3d& t = joint.offset.translation();
      chain[k] = chain[m] + (m == root[k] ? (t - centre[root[k]]).norm() : t.norm());
    }
    if (joint.type == JointType::Prismatic) {
      // A mimic joint travels as far as its leader's limit takes it.
      const Joint* leader = joint.follows > 0 && static_cast<std::size_t>(joint.follows) < k
                                ? &scene.joints[static_cast<std::size_t>(joint.follows) - 1]
                                : nullptr;
      if (!leader && joint.limit > 0.0)
        chain[k] += joint.limit;
      else if (leader && (leader->limit > 0.0 || joint.times == 0.0))
        chain[k] += std::abs(joint.times) * leader->limit + std::abs(joint.plus);
      else
        out.warnings.push_back("joint " + std::to_string(joint.index) +
                               (leader ? " is prismatic and follows joint " + std::to_string(joint.follows) +
                                             ", which has no `maximum`"
                                       : std::string(" is prismatic without a `maximum`")) +
                               ": the camera frames it at zero travel "
                               "(use --distance and --target for a wider view)");
    }
    const Body& body = scene.bodies[k];
    if (!body.rendered) continue;
    const Eigen::Vector3d& c = centre[root[k]];
    double reach = 0.0;
    for (const Mesh& mesh : body.meshes)
      for (const Eigen::Vector3f& p : mesh.positions) {
        // A branch's first body's own points are measured from c itself (its joint's
        // motion keeps that distance); later bodies' from their frame's origin.
        const Eigen::Vector3d v = p.cast<double>();
        reach = std::max(reach, root[k] == k ? (v - c).norm() + chain[k] : v.norm());
      }
    Sphere& s = branch[root[k]];
    s.radius = std::max(s.radius, root[k] == k ? reach : chain[k] + reach);
    branch_moving[root[k]] = true;
  }
  Sphere moving{Eigen::Vector3d::Zero(), 0.0};
  bool any_moving = false;
  for (std::size_t r = 1; r <= n; ++r) {
    if (!branch_moving[r]) continue;
    moving = any_moving ? enclosing_sphere(moving, branch[r]) : branch[r];
    any_moving = true;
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
