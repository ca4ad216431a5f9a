#include "geometry/collision/support.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bondsim::geometry {

namespace {

double half_toward(double half, double d) { return d < 0 ? -half : half; }

Eigen::Vector3d support(const BoxShape& b, const Eigen::Vector3d& d) {
  return {half_toward(0.5 * b.size.x(), d.x()), half_toward(0.5 * b.size.y(), d.y()),
          half_toward(0.5 * b.size.z(), d.z())};
}
Eigen::Vector3d support(const SphereShape& s, const Eigen::Vector3d& d) {
  const double n = d.norm();
  return n > 0 ? Eigen::Vector3d(s.radius / n * d) : Eigen::Vector3d(0, 0, s.radius);
}
// The rim point of a circle of radius r in the xy plane farthest along d (its centre when
// d is along z).
Eigen::Vector2d rim(double r, const Eigen::Vector3d& d) {
  // Not std::hypot: no overflow is possible at scene sizes, and hypot was an eighth of
  // the support-function contact's time.
  const double n = std::sqrt(d.x() * d.x() + d.y() * d.y());
  return n > 0 ? Eigen::Vector2d(r / n * d.x(), r / n * d.y()) : Eigen::Vector2d::Zero();
}
Eigen::Vector3d support(const CylinderShape& c, const Eigen::Vector3d& d) {
  const Eigen::Vector2d xy = rim(c.radius, d);
  return {xy.x(), xy.y(), half_toward(0.5 * c.length, d.z())};
}
Eigen::Vector3d support(const ConeShape& c, const Eigen::Vector3d& d) {
  // The apex or the base rim, whichever reaches farther along d.
  const double h = 0.5 * c.length;
  const Eigen::Vector2d xy = rim(c.radius, d);
  const double base = xy.x() * d.x() + xy.y() * d.y() - h * d.z();
  if (h * d.z() >= base) return {0, 0, h};
  return {xy.x(), xy.y(), -h};
}
Eigen::Vector3d support(const ConvexShape& c, const Eigen::Vector3d& d) {
  double best = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (const auto& v : c.vertices) {
    const double s = v.dot(d);
    if (s > best) {
      best = s;
      out = v;
    }
  }
  return out;
}
Eigen::Vector3d support(const MeshShape&, const Eigen::Vector3d&) {
  throw std::invalid_argument("support_point: a triangle mesh, expected a convex primitive");
}

}  // namespace

bool has_support(const ShapeGeometry& shape) { return !std::holds_alternative<MeshShape>(shape); }

Eigen::Vector3d support_point(const ShapeGeometry& shape, const Eigen::Vector3d& d) {
  return std::visit([&](const auto& s) { return support(s, d); }, shape);
}

}  // namespace bondsim::geometry
