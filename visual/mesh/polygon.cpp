#include "visual/mesh/polygon.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bondsim::visual {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Proper or touching intersection of closed segments ab and cd.
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
               double o) {  // r on segment pq, given collinear (o == 0)
    return o == 0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

// p strictly inside or on the boundary of triangle abc (counter-clockwise).
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

double signed_area2(const std::vector<Eigen::Vector2d>& polygon) {
  double s = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % n];
    s += p.x() * q.y() - q.x() * p.y();
  }
  return s;
}

void check_simple_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) throw std::invalid_argument(std::to_string(n) + " corners, at least 3 needed");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (polygon[i] == polygon[j])
        throw std::invalid_argument("corners " + std::to_string(i + 1) + " and " +
                                    std::to_string(j + 1) + " coincide");
  // Non-adjacent edges must not meet; adjacent edges share exactly their common corner
  // unless they fold back onto each other (collinear and overlapping).
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& c = polygon[j];
      const auto& d = polygon[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      bool bad = false;
      if (!adjacent) {
        bad = segments_meet(a, b, c, d);
      } else {
        // Shared corner s, other ends u and v: folding back means collinear with u and v
        // on the same side of s.
        const auto& s = j == i + 1 ? b : a;
        const auto& u = j == i + 1 ? a : b;
        const auto& v = j == i + 1 ? d : c;
        bad = cross(s, u, v) == 0 && (u - s).dot(v - s) > 0;
      }
      if (bad)
        throw std::invalid_argument("edges " + std::to_string(i + 1) + "-" +
                                    std::to_string((i + 1) % n + 1) + " and " +
                                    std::to_string(j + 1) + "-" + std::to_string((j + 1) % n + 1) +
                                    " cross");
    }
  }
  if (signed_area2(polygon) == 0.0) throw std::invalid_argument("zero area");
}

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<int> left;
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) left.push_back(i);
  std::vector<std::array<int, 3>> triangles;
  auto at = [&](int k) -> const Eigen::Vector2d& {
    return polygon[static_cast<std::size_t>(left[static_cast<std::size_t>(k)])];
  };
  while (left.size() > 3) {
    const int m = static_cast<int>(left.size());
    bool clipped = false;
    for (int k = 0; k < m && !clipped; ++k) {
      const int kp = (k + m - 1) % m, kn = (k + 1) % m;
      const auto &a = at(kp), &b = at(k), &c = at(kn);
      if (cross(a, b, c) <= 0) continue;  // reflex or flat corner: not an ear
      bool empty = true;
      for (int r = 0; r < m && empty; ++r)
        if (r != kp && r != k && r != kn && in_triangle(at(r), a, b, c)) empty = false;
      if (!empty) continue;
      triangles.push_back({left[static_cast<std::size_t>(kp)], left[static_cast<std::size_t>(k)],
                           left[static_cast<std::size_t>(kn)]});
      left.erase(left.begin() + k);
      clipped = true;
    }
    // A simple polygon always has an ear (two, in fact); collinear corners only remain
    // when all remaining corners lie on a line, which carries no area.
    if (!clipped) break;
  }
  if (left.size() == 3 && cross(at(0), at(1), at(2)) > 0)
    triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

}  // namespace bondsim::visual
