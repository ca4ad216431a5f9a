#include "visual/render/scene_bounds.h"

#include <stdexcept>
#include <string>

namespace bondsim::visual {

SceneBounds::SceneBounds(const Scene& scene) {
  local_boxes_.resize(scene.bodies.size());
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& body = scene.bodies[b];
    if (!body.rendered) continue;
    for (const Mesh& mesh : body.meshes)
      for (const Eigen::Vector3f& p : mesh.positions) local_boxes_[b].extend(p.cast<double>());
  }
}

void SceneBounds::extend(Eigen::AlignedBox3d& box, std::span<const Eigen::Isometry3d> body_poses) const {
  if (body_poses.size() != local_boxes_.size())
    throw std::invalid_argument("scene bounds: " + std::to_string(body_poses.size()) +
                                " body poses given, expected " + std::to_string(local_boxes_.size()));
  for (std::size_t b = 0; b < local_boxes_.size(); ++b) {
    const Eigen::AlignedBox3d& local = local_boxes_[b];
    if (local.isEmpty()) continue;
    for (int corner = 0; corner < 8; ++corner)
      box.extend(body_poses[b] * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
}

Eigen::AlignedBox3d SceneBounds::at(std::span<const Eigen::Isometry3d> body_poses) const {
  Eigen::AlignedBox3d box;
  extend(box, body_poses);
  return box;
}

Sphere bounding_sphere(const Eigen::AlignedBox3d& box) {
  if (box.isEmpty()) return Sphere{Eigen::Vector3d::Zero(), 1.0};
  const double radius = 0.5 * box.diagonal().norm();
  return Sphere{box.center(), radius > 0.0 ? radius : 1.0};
}

}  // namespace bondsim::visual
