#include "geometry/collision/manifold.h"

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>  // cross()

namespace bondsim::geometry {

namespace {

// Where a contact is, for spreading the manifold: midway between its witness points.
Eigen::Vector3d where(const ContactPoint& p) { return 0.5 * (p.on_a + p.on_b); }

// Area of the triangle a, b, c.
double area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// The area a point adds to the convex polygon of the chosen points (a triangle, in the
// order chosen): the largest triangle it spans with one of the polygon's edges, when it
// lies outside that edge.  Zero for a point inside or on the polygon.
double added_area(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& p,
                  const Eigen::Vector3d& normal) {
  double best = 0;
  const std::size_t n = polygon.size();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& q : polygon) centre += q;
  centre /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = polygon[i];
    const Eigen::Vector3d& b = polygon[(i + 1) % n];
    // Outside the edge a-b: on the other side of it from the centre, in the plane
    // across the normal.
    const Eigen::Vector3d edge_normal = (b - a).cross(normal);
    const double side_p = edge_normal.dot(p - a);
    const double side_c = edge_normal.dot(centre - a);
    if (side_p * side_c < 0) best = std::max(best, area(a, b, p));
  }
  return best;
}

}  // namespace

std::vector<ContactPoint> reduce_manifold(const std::vector<ContactPoint>& points,
                                          std::size_t max_points) {
  if (points.empty() || max_points == 0) return {};
  std::vector<bool> taken(points.size(), false);
  std::vector<ContactPoint> out;
  std::vector<Eigen::Vector3d> chosen;

  auto take = [&](std::size_t i) {
    taken[i] = true;
    out.push_back(points[i]);
    chosen.push_back(where(points[i]));
  };

  std::size_t deepest = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].distance < points[deepest].distance) deepest = i;
  take(deepest);
  const Eigen::Vector3d normal = points[deepest].normal;

  // Each further point must add something (distance, then area) beyond rounding (1e-9
  // of the unit, mm in the scene): coinciding points, or points on a line already
  // spanned, are not repeated.  Beyond four points added_area would need the chosen
  // points in polygon order, which the first four always are.
  constexpr double kTiny = 1e-9;
  double span = 0;
  while (out.size() < std::min<std::size_t>(max_points, 4)) {
    double best_gain = chosen.size() == 1 ? kTiny : kTiny * span;
    std::size_t best = points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (taken[i]) continue;
      const Eigen::Vector3d p = where(points[i]);
      double gain = 0;
      if (chosen.size() == 1) gain = (p - chosen[0]).norm();
      else if (chosen.size() == 2) gain = area(chosen[0], chosen[1], p);
      else gain = added_area(chosen, p, normal);
      if (gain > best_gain) {
        best_gain = gain;
        best = i;
      }
    }
    if (best == points.size()) break;
    if (chosen.size() == 1) span = best_gain;
    take(best);
  }
  return out;
}

}  // namespace bondsim::geometry
