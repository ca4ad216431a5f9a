#include "geometry/collision/point_depth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace bondsim::geometry {

namespace {

// Inside a convex set that is the intersection of half-spaces, the distance to the
// surface is the least distance to their planes; every function below takes the least
// over the pieces of the surface, so a point outside comes out <= 0.

double depth(const BoxShape& b, const Eigen::Vector3d& x) {
  return (0.5 * b.size - x.cwiseAbs()).minCoeff();
}
double depth(const SphereShape& s, const Eigen::Vector3d& x) { return s.radius - x.norm(); }
double depth(const CylinderShape& c, const Eigen::Vector3d& x) {
  return std::min(c.radius - std::sqrt(x.x() * x.x() + x.y() * x.y()), 0.5 * c.length - std::abs(x.z()));
}
double depth(const ConeShape& c, const Eigen::Vector3d& x) {
  // In the half-plane (rho, z) through the axis: the base line z = -h and the side line
  // from the rim (r, -h) to the apex (0, h); the cone is the triangle below the side
  // line, so inside the distance to the side is the distance to that line.
  const double h = 0.5 * c.length;
  const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());
  const double slant = std::sqrt(c.length * c.length + c.radius * c.radius);
  // Unit outward normal of the side line: (2h, r) / slant; the line passes through (0, h).
  const double to_side = (c.radius * h - (c.length * rho + c.radius * x.z())) / slant;
  return std::min(to_side, x.z() + h);
}
double depth(const ConvexShape& c, const Eigen::Vector3d& x) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& face : c.faces) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // Newell's normal, as the axes use
    for (std::size_t i = 0; i < face.size(); ++i)
      n += c.vertices[static_cast<std::size_t>(face[i])].cross(
          c.vertices[static_cast<std::size_t>(face[(i + 1) % face.size()])]);
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    least = std::min(least, n.dot(c.vertices[static_cast<std::size_t>(face[0])] - x));
  }
  return least;
}
double depth(const MeshShape&, const Eigen::Vector3d&) { return -std::numeric_limits<double>::infinity(); }

// The distance from the point (u, v) of the plane to the segment p-q.
double to_segment(const Eigen::Vector2d& x, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d e = q - p;
  const double t = std::clamp((x - p).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (x - (p + t * e)).norm();
}

double distance(const BoxShape& b, const Eigen::Vector3d& x) {
  return (x.cwiseAbs() - 0.5 * b.size).cwiseMax(0.0).norm();
}
double distance(const SphereShape& s, const Eigen::Vector3d& x) { return std::max(0.0, x.norm() - s.radius); }
double distance(const CylinderShape& c, const Eigen::Vector3d& x) {
  // In the half-plane (rho, z): the distance to the rectangle [0, r] x [-l/2, l/2].
  const double rho = std::sqrt(x.x() * x.x() + x.y() * x.y());
  return std::hypot(std::max(0.0, rho - c.radius), std::max(0.0, std::abs(x.z()) - 0.5 * c.length));
}
double distance(const ConeShape& c, const Eigen::Vector3d& x) {
  // In the half-plane (rho, z): the distance to the triangle (0, -h), (r, -h), (0, h),
  // whose outer edges are the base and the side (the axis edge faces rho < 0).
  if (depth(c, x) >= 0) return 0;
  const double h = 0.5 * c.length;
  const Eigen::Vector2d p(std::sqrt(x.x() * x.x() + x.y() * x.y()), x.z());
  return std::min(to_segment(p, {0, -h}, {c.radius, -h}), to_segment(p, {c.radius, -h}, {0, h}));
}
double distance(const ConvexShape& c, const Eigen::Vector3d& x) {
  if (depth(c, x) >= 0) return 0;
  double least = std::numeric_limits<double>::infinity();
  for (const auto& v : c.vertices) least = std::min(least, (v - x).norm());
  return least;
}
double distance(const MeshShape&, const Eigen::Vector3d&) { return std::numeric_limits<double>::infinity(); }

}  // namespace

double segment_depth(const BoxShape& box, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d half = 0.5 * box.size;
  const Eigen::Vector3d e = q - p;
  std::array<Eigen::Vector3d, 6> axes;
  std::size_t count = 0;
  for (int i = 0; i < 3; ++i) axes[count++] = Eigen::Vector3d::Unit(i);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(i).cross(e);
    if (n.norm() > 1e-12 * e.norm()) axes[count++] = n.normalized();
  }
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& n = axes[k];
    const double reach = half.x() * std::abs(n.x()) + half.y() * std::abs(n.y()) + half.z() * std::abs(n.z());
    // Overlap along +n and -n: the segment's support plus the box's.
    least = std::min({least, std::max(n.dot(p), n.dot(q)) + reach, reach - std::min(n.dot(p), n.dot(q))});
  }
  return std::max(0.0, least);
}

double point_distance(const ShapeGeometry& shape, const Eigen::Vector3d& x) {
  return std::visit([&](const auto& s) { return distance(s, x); }, shape);
}

double point_depth(const ShapeGeometry& shape, const Eigen::Vector3d& x) {
  return std::visit([&](const auto& s) { return depth(s, x); }, shape);
}

}  // namespace bondsim::geometry
