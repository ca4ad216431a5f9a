#include "visual/mesh/mesh_ops.h"

#include <stdexcept>

namespace bondsim::visual {

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& T) {
  Mesh out;
  out.indices = mesh.indices;
  out.positions.reserve(mesh.positions.size());
  out.normals.reserve(mesh.normals.size());
  const Eigen::Matrix3d R = T.linear();
  for (const auto& p : mesh.positions)
    out.positions.push_back((T * p.cast<double>()).cast<float>());
  for (const auto& n : mesh.normals) out.normals.push_back((R * n.cast<double>()).cast<float>());
  return out;
}

void scale_positions(Mesh& mesh, double s) {
  for (auto& p : mesh.positions) p = (p.cast<double>() * s).cast<float>();
}

void check_well_formed(const Mesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size())
    throw std::logic_error("mesh: one normal per position expected");
  if (mesh.indices.size() % 3 != 0) throw std::logic_error("mesh: indices not in threes");
  for (const auto i : mesh.indices)
    if (i >= mesh.positions.size()) throw std::logic_error("mesh: index out of range");
}

}  // namespace bondsim::visual
