#include "geometry/collision/fcl_shape.h"

#include <stdexcept>
#include <string>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

namespace bondsim::geometry {

namespace {

void require_positive(double v, const char* what, const std::string& source) {
  if (!(v > 0))
    throw std::invalid_argument(source + ": " + what + " " + std::to_string(v) +
                                ", expected a positive size");
}

std::shared_ptr<fcl::CollisionGeometryd> make(const BoxShape& b, const std::string& source) {
  for (int i = 0; i < 3; ++i) require_positive(b.size[i], "box edge", source);
  return std::make_shared<fcl::Boxd>(b.size);
}
std::shared_ptr<fcl::CollisionGeometryd> make(const SphereShape& s, const std::string& source) {
  require_positive(s.radius, "sphere radius", source);
  return std::make_shared<fcl::Sphered>(s.radius);
}
std::shared_ptr<fcl::CollisionGeometryd> make(const CylinderShape& c, const std::string& source) {
  require_positive(c.radius, "cylinder radius", source);
  require_positive(c.length, "cylinder length", source);
  return std::make_shared<fcl::Cylinderd>(c.radius, c.length);
}
std::shared_ptr<fcl::CollisionGeometryd> make(const ConeShape& c, const std::string& source) {
  require_positive(c.radius, "cone radius", source);
  require_positive(c.length, "cone length", source);
  return std::make_shared<fcl::Coned>(c.radius, c.length);
}

std::shared_ptr<fcl::CollisionGeometryd> make(const ConvexShape& c, const std::string& source) {
  if (c.vertices.size() < 4 || c.faces.empty())
    throw std::invalid_argument(source + ": a convex shape with " +
                                std::to_string(c.vertices.size()) +
                                " vertices, expected a solid (4 or more)");
  // FCL's face list: for each face its vertex count, then its indices.
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(c.vertices.begin(), c.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& f : c.faces) {
    faces->push_back(static_cast<int>(f.size()));
    for (int i : f) {
      if (i < 0 || static_cast<std::size_t>(i) >= c.vertices.size())
        throw std::invalid_argument(source + ": face index " + std::to_string(i) +
                                    ", expected 0 .. " + std::to_string(c.vertices.size() - 1));
      faces->push_back(i);
    }
  }
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(c.faces.size()), faces);
}

std::shared_ptr<fcl::CollisionGeometryd> make(const MeshShape& m, const std::string& source) {
  if (!m.soup || m.soup->triangles.empty())
    throw std::invalid_argument(source + ": a mesh with no triangles, expected a closed mesh");
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(m.soup->positions.begin(), m.soup->positions.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(m.soup->triangles.size());
  for (const auto& t : m.soup->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

}  // namespace

FclShape make_fcl_shape(const CollisionShape& shape) {
  FclShape out;
  out.local = shape.local;
  out.source = shape.source;
  out.is_mesh = std::holds_alternative<MeshShape>(shape.geometry);
  out.exact = shape.geometry;
  out.geometry = std::visit([&](const auto& g) { return make(g, shape.source); }, shape.geometry);
  out.geometry->computeLocalAABB();
  return out;
}

}  // namespace bondsim::geometry
