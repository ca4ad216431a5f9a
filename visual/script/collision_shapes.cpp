#include "visual/script/collision_shapes.h"

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "visual/mesh/primitives.h"

namespace bondsim::visual {

namespace {

using geometry::CollisionShape;

Eigen::Isometry3d shifted(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// A solid between two rings of the same count (counter-clockwise seen from +z): the
// bottom ring's face, the top ring's face, and one quadrilateral per side.
geometry::ConvexShape between_rings(const std::vector<Eigen::Vector3d>& bottom,
                                    const std::vector<Eigen::Vector3d>& top) {
  geometry::ConvexShape c;
  const int n = static_cast<int>(bottom.size());
  c.vertices = bottom;
  c.vertices.insert(c.vertices.end(), top.begin(), top.end());
  std::vector<int> bottom_face, top_face;
  for (int i = n - 1; i >= 0; --i) bottom_face.push_back(i);  // seen from below
  for (int i = 0; i < n; ++i) top_face.push_back(n + i);
  c.faces.push_back(bottom_face);
  c.faces.push_back(top_face);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    c.faces.push_back({i, j, n + j, n + i});
  }
  return c;
}

double signed_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

// Convex when every corner turns the same way as the polygon (no reflex corner).
bool is_convex(const std::vector<Eigen::Vector2d>& p, double orientation) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[(i + 1) % p.size()] - p[i];
    const Eigen::Vector2d b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    if ((a.x() * b.y() - a.y() * b.x()) * orientation < 0) return false;
  }
  return true;
}

CollisionShape mesh_shape(const Mesh& mesh, const std::string& source) {
  CollisionShape s;
  s.geometry = geometry::MeshShape{welded_soup(mesh, source)};
  s.source = source;
  return s;
}

}  // namespace

std::shared_ptr<const geometry::TriangleSoup> welded_soup(const Mesh& mesh, const std::string& source) {
  auto soup = std::make_shared<geometry::TriangleSoup>();
  soup->source = source;
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto [it, added] = index.try_emplace(std::make_tuple(p.x(), p.y(), p.z()),
                                               static_cast<std::uint32_t>(soup->positions.size()));
    if (added) soup->positions.push_back(p.cast<double>());
    remap[i] = it->second;
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    soup->triangles.push_back(
        {remap[mesh.indices[t]], remap[mesh.indices[t + 1]], remap[mesh.indices[t + 2]]});
  return soup;
}

CollisionShape collision_shape(const ast::Cube& c) {
  CollisionShape s;
  s.geometry = geometry::BoxShape{c.size};
  s.local = shifted(0.5 * c.size.x(), 0.5 * c.size.y(), 0.5 * c.size.z());
  return s;
}

CollisionShape collision_shape(const ast::Cylinder& c) {
  CollisionShape s;
  s.geometry = geometry::CylinderShape{0.5 * c.diameter, c.length};
  s.local = shifted(0, 0, 0.5 * c.length);
  return s;
}

CollisionShape collision_shape(const ast::Sphere& sp) {
  CollisionShape s;
  s.geometry = geometry::SphereShape{0.5 * sp.diameter};
  return s;
}

CollisionShape collision_shape(const ast::Cone& c) {
  CollisionShape s;
  if (c.top == 0.0) {
    s.geometry = geometry::ConeShape{0.5 * c.diameter, c.length};
    s.local = shifted(0, 0, 0.5 * c.length);
    return s;
  }
  // A truncated cone: the drawn mesh's rings (first corner on +x, primitives.h).
  std::vector<Eigen::Vector3d> bottom, top;
  for (int i = 0; i < c.resolution; ++i) {
    const double a = 2.0 * std::numbers::pi * i / c.resolution;
    bottom.emplace_back(0.5 * c.diameter * std::cos(a), 0.5 * c.diameter * std::sin(a), 0.0);
    top.emplace_back(0.5 * c.top * std::cos(a), 0.5 * c.top * std::sin(a), c.length);
  }
  s.geometry = between_rings(bottom, top);
  return s;
}

CollisionShape collision_shape(const ast::Prism& p) {
  const double orientation = signed_area(p.polygon) >= 0 ? 1.0 : -1.0;
  if (!is_convex(p.polygon, orientation)) return mesh_shape(make_prism(p.polygon, p.length), "prism");
  std::vector<Eigen::Vector3d> bottom, top;
  for (std::size_t i = 0; i < p.polygon.size(); ++i) {
    const auto& q = orientation > 0 ? p.polygon[i] : p.polygon[p.polygon.size() - 1 - i];
    bottom.emplace_back(q.x(), q.y(), 0.0);
    top.emplace_back(q.x(), q.y(), p.length);
  }
  CollisionShape s;
  s.geometry = between_rings(bottom, top);
  return s;
}

CollisionShape collision_shape(const ast::Module& m) {
  return mesh_shape(make_module(m.vertices, m.faces), "module");
}

}  // namespace bondsim::visual
