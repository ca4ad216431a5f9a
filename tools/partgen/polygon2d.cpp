#include "tools/partgen/polygon2d.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bondsim::partgen {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// p strictly inside triangle abc (CCW), or on its boundary: a point touching an ear
// would make the ear's diagonal cut through the polygon, so boundary counts.
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

// Do the closed segments ab and cd share a point?
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) ||
         (d4 == 0 && on(a, b, d));
}

// A simple loop: no two edges meet except neighbours at their shared corner.
bool is_simple(const Polygon& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

}  // namespace

double signed_area(const Polygon& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

Polygon arc(const Eigen::Vector2d& centre, double radius, double from, double to, int segments) {
  if (segments < 1) throw std::invalid_argument("arc: segments " + std::to_string(segments) + ", expected >= 1");
  Polygon out;
  out.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const double a = from + (to - from) * static_cast<double>(i) / static_cast<double>(segments);
    // At multiples of pi/2 one of cos, sin is 0 but computes as ~1e-16: snap it, so
    // that a quarter point lies exactly on the axis-parallel line it should.
    double c = std::cos(a), s = std::sin(a);
    if (std::abs(c) < 1e-15) c = 0.0;
    if (std::abs(s) < 1e-15) s = 0.0;
    out.emplace_back(centre.x() + radius * c, centre.y() + radius * s);
  }
  return out;
}

Polygon regular_polygon(const Eigen::Vector2d& centre, double radius, int n, double phase) {
  if (n < 3) throw std::invalid_argument("regular_polygon: n " + std::to_string(n) + ", expected >= 3");
  Polygon out = arc(centre, radius, phase, phase + 2.0 * std::numbers::pi, n);
  out.pop_back();  // the closing point repeats the first
  return out;
}

Polygon convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

std::vector<std::array<std::size_t, 3>> triangulate(const Polygon& p) {
  if (p.size() < 3) {
    throw std::invalid_argument("triangulate: " + std::to_string(p.size()) +
                                " points, expected a polygon of at least 3");
  }
  if (!is_simple(p)) {
    throw std::invalid_argument("triangulate: edges cross or touch, expected a simple polygon");
  }
  std::vector<std::size_t> ring(p.size());
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = i;
  if (signed_area(p) < 0.0) std::reverse(ring.begin(), ring.end());
  std::vector<std::array<std::size_t, 3>> out;
  out.reserve(p.size() - 2);
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < ring.size() && !clipped; ++i) {
      const std::size_t ia = ring[(i + ring.size() - 1) % ring.size()];
      const std::size_t ib = ring[i];
      const std::size_t ic = ring[(i + 1) % ring.size()];
      if (cross(p[ia], p[ib], p[ic]) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (const std::size_t j : ring) {
        if (j == ia || j == ib || j == ic) continue;
        if (in_triangle(p[j], p[ia], p[ib], p[ic])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("triangulate: no ear found, expected a simple polygon");
  }
  out.push_back({ring[0], ring[1], ring[2]});
  if (signed_area(p) < 0.0) {
    for (auto& t : out) std::swap(t[1], t[2]);  // keep the caller's orientation
  }
  return out;
}

}  // namespace bondsim::partgen
