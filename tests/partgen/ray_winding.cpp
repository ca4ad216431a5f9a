#include "tests/partgen/ray_winding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace bondsim::testing {
namespace {

// orient(a, b, p) with a canonical order of (a, b), so that the two triangles sharing
// an edge get exactly opposite values for the same point: a ray never slips between
// them or hits both.
double edge_side(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const bool swap = b.x() < a.x() || (b.x() == a.x() && b.y() < a.y());
  const Eigen::Vector2d& s = swap ? b : a;
  const Eigen::Vector2d& t = swap ? a : b;
  const double v = (t.x() - s.x()) * (p.y() - s.y()) - (t.y() - s.y()) * (p.x() - s.x());
  return swap ? -v : v;
}

struct Projected {
  std::array<Eigen::Vector2d, 3> uv;
  std::array<double, 3> depth;
  double area2;  // signed, > 0 when counter-clockwise seen from the ray's far end
};

std::vector<Projected> project(const geometry::TriangleSoup& soup, int axis) {
  const int iu = (axis + 1) % 3, iv = (axis + 2) % 3;
  std::vector<Projected> out;
  out.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) {
    Projected p{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& q = soup.positions[t[k]];
      p.uv[k] = {q[iu], q[iv]};
      p.depth[k] = q[axis];
    }
    p.area2 = edge_side(p.uv[0], p.uv[1], p.uv[2]);
    if (p.area2 != 0.0) out.push_back(p);  // edge-on faces are never crossed
  }
  return out;
}

// Which side of the edge ab the ray through p passes, +1 or -1, never 0: a ray exactly
// on an edge line is taken as moved by (e, e^2) for an infinitesimal e > 0 (a fixed
// geometric perturbation, so edges meeting at a corner all agree).  With the canonical
// order of edge_side, the edge's canonical direction (s -> t) has dx >= 0, and
// (t - s) x (e, e^2) = dx e^2 - dy e has the sign of -dy, or of dx when dy = 0.
int side_sign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double value) {
  if (value != 0.0) return value > 0 ? 1 : -1;
  const bool swap = b.x() < a.x() || (b.x() == a.x() && b.y() < a.y());
  const Eigen::Vector2d d = swap ? Eigen::Vector2d(a - b) : Eigen::Vector2d(b - a);
  const int canonical = d.y() != 0.0 ? (d.y() > 0 ? -1 : 1) : 1;
  return swap ? -canonical : canonical;
}

// Crossing of the ray through uv with triangle p: the depth, and +1 entering / -1
// leaving; false when the ray misses.
bool crossing(const Projected& p, const Eigen::Vector2d& uv, double& depth, int& delta) {
  const double w0 = edge_side(p.uv[1], p.uv[2], uv);
  const double w1 = edge_side(p.uv[2], p.uv[0], uv);
  const double w2 = edge_side(p.uv[0], p.uv[1], uv);
  const int want = p.area2 > 0 ? 1 : -1;
  if (side_sign(p.uv[1], p.uv[2], w0) != want || side_sign(p.uv[2], p.uv[0], w1) != want ||
      side_sign(p.uv[0], p.uv[1], w2) != want) {
    return false;
  }
  depth = (w0 * p.depth[0] + w1 * p.depth[1] + w2 * p.depth[2]) / (w0 + w1 + w2);
  delta = p.area2 > 0 ? -1 : +1;  // outward normal along the ray: leaving
  return true;
}

}  // namespace

RayCensus cast_rays(const geometry::TriangleSoup& soup, int axis, int cells) {
  const auto tris = project(soup, axis);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : tris) {
    for (const auto& q : p.uv) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  const Eigen::Vector2d step = (hi - lo) / cells;
  const auto n = static_cast<std::size_t>(cells);
  // Bucket the triangles by the cells their projections touch.
  std::vector<std::vector<std::size_t>> bucket(n * n);
  auto cell_of = [&](double x, double l, double s) {
    return static_cast<std::size_t>(std::clamp(std::floor((x - l) / s), 0.0, cells - 1.0));
  };
  for (std::size_t i = 0; i < tris.size(); ++i) {
    Eigen::Vector2d a = tris[i].uv[0].cwiseMin(tris[i].uv[1]).cwiseMin(tris[i].uv[2]);
    Eigen::Vector2d b = tris[i].uv[0].cwiseMax(tris[i].uv[1]).cwiseMax(tris[i].uv[2]);
    for (std::size_t u = cell_of(a.x(), lo.x(), step.x()); u <= cell_of(b.x(), lo.x(), step.x()); ++u) {
      for (std::size_t v = cell_of(a.y(), lo.y(), step.y()); v <= cell_of(b.y(), lo.y(), step.y()); ++v) {
        bucket[u * n + v].push_back(i);
      }
    }
  }
  RayCensus census;
  std::vector<std::pair<double, int>> hits;
  for (std::size_t u = 0; u < n; ++u) {
    for (std::size_t v = 0; v < n; ++v) {
      // Cell centres, nudged by an odd fraction of a cell so that rays avoid the round
      // coordinates where the parts' corners and edges lie.
      const Eigen::Vector2d uv(lo.x() + (static_cast<double>(u) + 0.5 + 1.234567e-4) * step.x(),
                               lo.y() + (static_cast<double>(v) + 0.5 + 7.654321e-5) * step.y());
      hits.clear();
      for (const std::size_t i : bucket[u * n + v]) {
        double d = 0.0;
        int delta = 0;
        if (crossing(tris[i], uv, d, delta)) hits.emplace_back(d, delta);
      }
      std::sort(hits.begin(), hits.end());  // at equal depth, leaving (-1) first
      ++census.rays;
      int winding = 0;
      double inside = 0.0, overlap = 0.0, negative = 0.0;
      for (std::size_t k = 0; k < hits.size(); ++k) {
        winding += hits[k].second;
        const double len = k + 1 < hits.size() ? hits[k + 1].first - hits[k].first : 0.0;
        if (winding >= 1) inside += len;
        overlap = winding >= 2 ? overlap + len : 0.0;
        negative = winding < 0 ? negative + len : 0.0;
        census.longest_overlap = std::max(census.longest_overlap, overlap);
        census.longest_negative = std::max(census.longest_negative, negative);
      }
      if (winding != 0) census.ends_outside = false;
      census.inside_volume += inside * step.x() * step.y();
    }
  }
  return census;
}

int winding_at(const geometry::TriangleSoup& soup, const Eigen::Vector3d& p) {
  int winding = 0;
  const Eigen::Vector2d uv(p.x(), p.y());
  for (const auto& t : project(soup, 2)) {
    double d = 0.0;
    int delta = 0;
    // Crossings above the point, counted back from +infinity where the winding is 0.
    if (crossing(t, uv, d, delta) && d > p.z()) winding -= delta;
  }
  return winding;
}

}  // namespace bondsim::testing
