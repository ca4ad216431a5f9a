#pragma once
// Independent checks of a triangle mesh for the tests: enclosed volume by the divergence
// theorem, closedness and consistent winding by counting directed edges, and whether
// the stored normals agree with the winding.

#include <array>
#include <map>
#include <string>
#include <utility>

#include "visual/scene/scene.h"

namespace bondsim::testing {

// Sum over triangles of a . (b x c) / 6: the volume enclosed by a closed mesh wound
// counter-clockwise from outside (negative if wound inward).
inline double signed_volume(const visual::Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// "" if, with corners welded by exact position, every directed edge a->b occurs once
// and its reverse b->a once (closed, two-manifold along edges, consistently wound);
// otherwise the first problem found.
inline std::string closed_problem(const visual::Mesh& m) {
  std::map<std::array<float, 3>, int> id;
  auto weld = [&](std::uint32_t i) {
    const auto& p = m.positions[i];
    return id.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(id.size())).first->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const int v[3] = {weld(m.indices[t]), weld(m.indices[t + 1]), weld(m.indices[t + 2])};
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1) return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " used " + std::to_string(n) + " times";
    const auto r = directed.find({e.second, e.first});
    if (r == directed.end() || r->second != 1)
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " has no opposite";
  }
  return "";
}

// Smallest cosine between a triangle's winding normal and its corners' stored normals.
inline double min_normal_agreement(const visual::Mesh& m) {
  double worst = 1.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k)
      worst = std::min(worst, n.dot(m.normals[m.indices[t + static_cast<std::size_t>(k)]].cast<double>()));
  }
  return worst;
}

}  // namespace bondsim::testing
