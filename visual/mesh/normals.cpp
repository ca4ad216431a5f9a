#include "visual/mesh/normals.h"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace bondsim::visual {

Mesh shade_with_feature_angle(const std::vector<Eigen::Vector3d>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              double scale, double feature_angle_deg) {
  const std::size_t nv = positions.size();
  std::vector<Eigen::Vector3d> unit(triangles.size());     // zero for a degenerate triangle
  std::vector<std::array<double, 3>> angle(triangles.size());  // at each corner, radians
  std::vector<std::vector<std::uint32_t>> around(nv);      // triangles at each vertex
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (const auto v : tri)
      if (v >= nv) throw std::invalid_argument("triangle index beyond the vertex list");
    const Eigen::Vector3d& a = positions[tri[0]];
    const Eigen::Vector3d n = (positions[tri[1]] - a).cross(positions[tri[2]] - a);
    const double len = n.norm();
    unit[t] = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = positions[tri[k]];
      const Eigen::Vector3d e1 = positions[tri[(k + 1) % 3]] - p;
      const Eigen::Vector3d e2 = positions[tri[(k + 2) % 3]] - p;
      angle[t][k] = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    }
    for (const auto v : tri) around[v].push_back(static_cast<std::uint32_t>(t));
  }
  auto corner_angle = [&](std::uint32_t t, std::uint32_t v) {
    const auto& tri = triangles[t];
    return angle[t][tri[0] == v ? 0u : tri[1] == v ? 1u : 2u];
  };
  const double cos_feature = std::cos(feature_angle_deg * std::numbers::pi / 180.0);

  Mesh mesh;
  mesh.indices.reserve(3 * triangles.size());
  // (vertex, normal bits) -> output index; normals are compared exactly, which is what
  // corners smoothed over the same set of triangles produce.
  std::map<std::tuple<std::uint32_t, float, float, float>, std::uint32_t> shared;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const auto v : triangles[t]) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto u : around[v]) {
        // A degenerate triangle (no normal of its own) takes all its neighbours.
        if (unit[t].isZero() || unit[u].dot(unit[t]) >= cos_feature)
          sum += corner_angle(u, v) * unit[u];
      }
      Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
      if (sum.norm() > 0.0)
        n = (sum / sum.norm()).cast<float>();
      else if (!unit[t].isZero())
        n = unit[t].cast<float>();
      const auto key = std::make_tuple(v, n.x(), n.y(), n.z());
      auto [it, inserted] = shared.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (inserted) {
        mesh.positions.push_back((positions[v] * scale).cast<float>());
        mesh.normals.push_back(n);
      }
      mesh.indices.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace bondsim::visual
