#include "geometry/collision/manifold.h"

#include <algorithm>
#include <array>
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
// lies outside that edge.  Zero for a point inside or on the polygon.  The edges' data
// are computed once per polygon; the arithmetic per point is the same as from scratch.
class AddedArea {
 public:
  AddedArea(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& normal) : n_(polygon.size()) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& q : polygon) centre += q;
    centre /= static_cast<double>(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      a_[i] = polygon[i];
      b_[i] = polygon[(i + 1) % n_];
      // Outside the edge a-b: on the other side of it from the centre, in the plane
      // across the normal.
      edge_normal_[i] = (b_[i] - a_[i]).cross(normal);
      side_c_[i] = edge_normal_[i].dot(centre - a_[i]);
    }
  }
  double operator()(const Eigen::Vector3d& p) const {
    double best = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double side_p = edge_normal_[i].dot(p - a_[i]);
      if (side_p * side_c_[i] < 0) best = std::max(best, area(a_[i], b_[i], p));
    }
    return best;
  }

 private:
  static constexpr std::size_t kMax = 3;  // the manifold's fourth point is added to a triangle
  std::size_t n_;
  std::array<Eigen::Vector3d, kMax> a_, b_, edge_normal_;
  std::array<double, kMax> side_c_;
};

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
  // The positions once: each pass below reads them all.
  thread_local std::vector<Eigen::Vector3d> at;
  at.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) at[i] = where(points[i]);
  take(deepest);
  const Eigen::Vector3d normal = points[deepest].normal;

  // Each further point must add something (distance, then area) beyond rounding (1e-9
  // of the unit, mm in the scene): coinciding points, or points on a line already
  // spanned, are not repeated.  Beyond four points added_area would need the chosen
  // points in polygon order, which the first four always are.
  constexpr double kTiny = 1e-9;
  double span = 0;
  const std::size_t wanted = std::min<std::size_t>(max_points, 4);
  while (out.size() < wanted) {
    double best_gain = chosen.size() == 1 ? kTiny : kTiny * span;
    std::size_t best = points.size();
    auto consider = [&](const auto& gain_of) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (taken[i]) continue;
        const double gain = gain_of(at[i]);
        if (gain > best_gain) {
          best_gain = gain;
          best = i;
        }
      }
    };
    if (chosen.size() == 1) {
      const Eigen::Vector3d c0 = chosen[0];
      consider([&](const Eigen::Vector3d& p) { return (p - c0).norm(); });
    } else if (chosen.size() == 2) {
      const Eigen::Vector3d c0 = chosen[0], c1 = chosen[1];
      consider([&](const Eigen::Vector3d& p) { return area(c0, c1, p); });
    } else {
      consider(AddedArea(chosen, normal));
    }
    if (best == points.size()) break;
    if (chosen.size() == 1) span = best_gain;
    take(best);
  }
  return out;
}

}  // namespace bondsim::geometry
