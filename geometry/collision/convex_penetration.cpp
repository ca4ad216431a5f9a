#include "geometry/collision/convex_penetration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "geometry/collision/point_depth.h"
#include "geometry/collision/support.h"

namespace bondsim::geometry {

namespace {

using Eigen::Vector3d;

// The directions a shape contributes to the separating-axis set, in its own frame.
struct Axes {
  std::vector<Vector3d> faces;  // face normals (one sign; both are tried)
  std::vector<Vector3d> edges;  // edge directions
};

void add_axes(const BoxShape&, Axes& out) {
  for (int i = 0; i < 3; ++i) {
    out.faces.push_back(Vector3d::Unit(i));
    out.edges.push_back(Vector3d::Unit(i));
  }
}
void add_axes(const SphereShape&, Axes&) {}
void add_axes(const CylinderShape&, Axes& out) {
  out.faces.push_back(Vector3d::UnitZ());
  out.edges.push_back(Vector3d::UnitZ());
}
void add_axes(const ConeShape&, Axes& out) {
  out.faces.push_back(Vector3d::UnitZ());
  out.edges.push_back(Vector3d::UnitZ());
}
void add_axes(const ConvexShape& c, Axes& out) {
  for (const auto& face : c.faces) {
    // Newell's normal: exact for a planar face whatever its first corners.
    Vector3d n = Vector3d::Zero();
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Vector3d& p = c.vertices[static_cast<std::size_t>(face[i])];
      const Vector3d& q = c.vertices[static_cast<std::size_t>(face[(i + 1) % face.size()])];
      n += p.cross(q);
      // Each edge borders two faces, and parallel edges give the same axes: once each.
      const Vector3d e = q - p;
      if (!(e.norm() > 0)) continue;
      const Vector3d u = e.normalized();
      bool parallel = false;
      for (const auto& known : out.edges) parallel = parallel || u.cross(known).norm() < 1e-12;
      if (!parallel) out.edges.push_back(u);
    }
    if (n.norm() > 0) out.faces.push_back(n.normalized());
  }
}
void add_axes(const MeshShape&, Axes&) {
  throw std::invalid_argument("convex_contact: a triangle mesh, expected a convex primitive");
}

Axes axes_in(const ShapeGeometry& g, const Eigen::Matrix3d& rotation) {
  Axes local;
  std::visit([&](const auto& s) { add_axes(s, local); }, g);
  for (auto& v : local.faces) v = rotation * v;
  for (auto& v : local.edges) v = rotation * v;
  return local;
}

// Two local minima of f closer than this (rad) are not told apart by the refinement:
// support functions of the curved primitives change their minimising feature over
// larger angles than this (the polytope pairs, whose faces can be that close, are not
// refined).
constexpr double kBasin = 0.05;

// How far along a ridge of f (rad) its minimum is looked for at once (the bracket
// widens tenfold from 1e-3 rad up to this).
constexpr double kRidgeReach = 1.6;

enum class Origin { face_of_a, face_of_b, other };

struct Candidate {
  Vector3d n = Vector3d::UnitX();
  double f = std::numeric_limits<double>::infinity();
  Vector3d sa = Vector3d::Zero();  // A's support point along n
  Vector3d sb = Vector3d::Zero();  // B's support point along -n
  Origin origin = Origin::other;
};

class Overlap {
 public:
  Overlap(const ShapeGeometry& a, const Eigen::Isometry3d& ta, const ShapeGeometry& b,
          const Eigen::Isometry3d& tb)
      : a_(a), b_(b), ta_(ta), tb_(tb) {}

  Candidate at(const Vector3d& n, Origin origin) const {
    Candidate c;
    c.n = n;
    c.origin = origin;
    c.sa = ta_ * support_point(a_, ta_.linear().transpose() * n);
    c.sb = tb_ * support_point(b_, -(tb_.linear().transpose() * n));
    c.f = n.dot(c.sa - c.sb);
    return c;
  }

  // Descent on the unit sphere by gradient sampling: f is a support function, smooth
  // where both supports are unique and kinked where one jumps (a box's, a polytope's, a
  // cylinder's cap, across a face or an edge), and the minimiser often sits on a kink
  // (a sphere at a box's edge: n perpendicular to the edge).  The gradient of f at a
  // direction m is the support point w(m) = sa - sb of A - B; its part tangent to the
  // sphere at n, sampled at n and at four directions eps away, spans the gradients
  // near n, and the least vector of their convex hull is the steepest descent that
  // holds across the kinks within eps (zero when n is stationary there).  A step along
  // it is kept when it lowers f by the Armijo fraction; eps shrinks when n is
  // eps-stationary or no step lowers f, down to 1e-12 rad.
  // `known`, when given, is a minimum found already: a descent that comes within kBasin
  // of it, no lower, is taken to be in its basin and stops there.
  Candidate refine(Candidate c, const Candidate* known) const {
    // Any fixed direction off the usual axes: a sample must not fall on a kink.
    const Vector3d skew = Vector3d(0.3141592653589793, 0.5772156649015329, 0.7548776662466927);
    double t = 0;
    double eps = 1e-3;
    int steps_off_smooth = 0;
    for (int iteration = 0; iteration < 300 && eps >= 1e-12; ++iteration) {
      Vector3d t1 = c.n.cross(skew);
      if (t1.norm() < 1e-6) t1 = c.n.cross(Vector3d::UnitX());
      t1.normalize();
      const Vector3d t2 = c.n.cross(t1);
      std::array<Eigen::Vector2d, 5> tangent;
      const Vector3d w0 = c.sa - c.sb;
      tangent[0] = {w0.dot(t1), w0.dot(t2)};
      for (int k = 0; k < 4; ++k) {
        const Vector3d dir = (k & 1 ? -1.0 : 1.0) * (k < 2 ? t1 : t2);
        const Candidate s = at((c.n + eps * dir).normalized(), Origin::other);
        const Vector3d w = s.sa - s.sb;
        tangent[static_cast<std::size_t>(k + 1)] = {w.dot(t1), w.dot(t2)};
      }
      const double wn = w0.norm();
      // Where f is smooth within eps of n (the sampled gradients change linearly: no
      // support jumps there), a Newton step.  On the chart u -> (n + u1 t1 + u2 t2)
      // normalised, f is h(n + u) / sqrt(1 + |u|^2) (h the support function, degree one),
      // whose gradient at 0 is w0's tangent part and whose Hessian is the tangent block
      // of dw/dn (the central differences of the samples, which sit at u = +-eps) minus
      // f I.  Kept when it lowers f by the Armijo fraction of the predicted decrease;
      // else the gradient-sampling step below.  A curved-on-curved minimum takes a few
      // Newton steps instead of hundreds of descent steps.
      {
        const Eigen::Vector2d& g0 = tangent[0];
        const Eigen::Vector2d d1 = tangent[1] - tangent[2], d2 = tangent[3] - tangent[4];
        const Eigen::Vector2d c1 = tangent[1] + tangent[2] - 2 * g0, c2 = tangent[3] + tangent[4] - 2 * g0;
        const bool smooth = c1.norm() <= 0.05 * d1.norm() && c2.norm() <= 0.05 * d2.norm();
        Eigen::Matrix2d h;
        h.row(0) = d1.transpose() / (2 * eps);
        h.row(1) = d2.transpose() / (2 * eps);
        h = 0.5 * (h + h.transpose()).eval() - c.f * Eigen::Matrix2d::Identity();
        if (smooth && h(0, 0) > 0 && h.determinant() > 0 && g0.norm() > 0) {
          Eigen::Vector2d u = -h.inverse() * g0;
          if (u.norm() > 0.1) u *= 0.1 / u.norm();  // within the model's reach
          if (u.norm() < 1e-3 * eps) {
            // The smooth model puts the minimum well inside the sampling radius.
            eps *= 1e-3;
            continue;
          }
          const Candidate trial = at((c.n + u.x() * t1 + u.y() * t2).normalized(), Origin::other);
          if (trial.f <= c.f + 1e-4 * g0.dot(u)) {
            c = trial;
            if (known && c.f >= known->f && (c.n - known->n).norm() < kBasin) return c;
            continue;
          }
        }
      }
      // Off the smooth parts the descent zig-zags across a ridge of f (a curved shape's
      // side, where its support jumps between its two rims), slowly: the minimum along
      // the ridge, sought at once and every eighth step after, replaces n if lower.
      if (steps_off_smooth++ % 8 == 0) {
        const Candidate r = ridge_polish(c, eps, kRidgeReach);
        if (r.f < c.f) {
          c = r;
          if (known && c.f >= known->f && (c.n - known->n).norm() < kBasin) return c;
          continue;
        }
      }
      const Eigen::Vector2d g2 = least_in_hull(tangent);
      const Vector3d g = g2.x() * t1 + g2.y() * t2;
      const double gn = g.norm();
      if (!(gn > 1e-12 * wn)) {
        eps *= 1e-3;
        continue;
      }
      if (t == 0) t = 1 / wn;
      bool lowered = false;
      while (t * gn > 1e-3 * eps) {
        const Candidate trial = at((c.n - t * g).normalized(), Origin::other);
        if (trial.f <= c.f - 1e-4 * t * gn * gn) {
          c = trial;
          lowered = true;
          break;
        }
        t *= 0.5;
      }
      if (lowered && known && c.f >= known->f && (c.n - known->n).norm() < kBasin) return c;
      if (lowered) {
        t *= 2;
      } else {
        eps *= 1e-3;
        t = eps / gn;
      }
    }
    return ridge_polish(c, 1e-6, 1e-3);
  }

  // The descent zig-zags across a ridge of f (where one support jumps between two
  // points w1 and w2, f kinks along the great circle n . (w1 - w2) = 0: a curved shape at
  // a box's edge) and stops ~1e-7 rad short.  So: when the supports around n jump, the
  // minimum along that great circle, by bisection on its slope over +-1e-3 rad, replaces n if
  // it is lower.
  Candidate ridge_polish(const Candidate& c, double radius, double reach) const {
    const Vector3d skew = Vector3d(0.3141592653589793, 0.5772156649015329, 0.7548776662466927);
    const Vector3d t1 = c.n.cross(skew).normalized();
    const Vector3d t2 = c.n.cross(t1);
    // The jump of one shape's support (the other's moves a little between the samples
    // and would tilt the ridge).
    Vector3d jump = Vector3d::Zero();
    std::array<Candidate, 4> w;
    for (int k = 0; k < 4; ++k) {
      const Vector3d dir = (k & 1 ? -1.0 : 1.0) * (k < 2 ? t1 : t2);
      w[static_cast<std::size_t>(k)] = at((c.n + radius * dir).normalized(), Origin::other);
    }
    for (std::size_t i = 0; i < w.size(); ++i)
      for (std::size_t j = i + 1; j < w.size(); ++j)
        for (const Vector3d& d : {Vector3d(w[i].sa - w[j].sa), Vector3d(w[i].sb - w[j].sb)})
          if (d.norm() > jump.norm()) jump = d;
    // Three or more support points of one shape around n: n is a face normal of it (a
    // kink in every direction), not on a ridge.
    // Points closer than this are one support point (a smooth support moves by about
    // its radius of curvature times the sampling radius).
    const double same = 1e-6 * jump.norm() + 4 * radius * ((c.sa - c.sb).norm() + 1);
    auto distinct = [&](auto point) {
      int count = 0;
      for (std::size_t i = 0; i < w.size(); ++i) {
        bool seen = false;
        for (std::size_t j = 0; j < i; ++j) seen = seen || (point(w[i]) - point(w[j])).norm() <= same;
        if (!seen) ++count;
      }
      return count;
    };
    if (distinct([](const Candidate& x) { return x.sa; }) > 2 ||
        distinct([](const Candidate& x) { return x.sb; }) > 2)
      return c;
    const double scale = (c.sa - c.sb).norm() + 1;
    if (!(jump.norm() > 1e-6 * scale)) return c;
    return along_circle(c, jump.normalized(), reach);
  }

  // The minimum of f along the great circle across `axis` (unit), from `c` moved onto it,
  // within `reach` (rad) of there: where one support jumps across that circle (a ridge)
  // or not.  `c` itself when there is no bracketed minimum or it is not lower.
  Candidate along_circle(const Candidate& c, const Vector3d& axis, double reach) const {
    const double scale = (c.sa - c.sb).norm() + 1;
    Vector3d p = c.n - c.n.dot(axis) * axis;  // n moved onto the ridge
    if (!(p.norm() > 0.5)) return c;
    p.normalize();
    const Vector3d q = axis.cross(p);
    auto on_ridge = [&](double theta) {
      return at(std::cos(theta) * p + std::sin(theta) * q, Origin::other);
    };
    // Along the ridge the jump is across it, so both supports give the same slope
    // dF/dtheta = (dn/dtheta) . w: its zero, by bisection, to rounding (f itself is flat
    // there to second order and would fix theta only to ~1e-7).
    auto slope = [&](double theta, Candidate& at_theta) {
      at_theta = on_ridge(theta);
      return (-std::sin(theta) * p + std::cos(theta) * q).dot(at_theta.sa - at_theta.sb);
    };
    // Regula falsi with the Illinois halving: the slope is smooth along the ridge.
    // The bracket: +-1e-3 rad, widened tenfold up to `reach` until the slope changes sign.
    double lo = -1e-3, hi = 1e-3;
    Candidate f1, f2;
    double s_lo = slope(lo, f1), s_hi = slope(hi, f2);
    for (double width = 1e-3; !(s_lo < 0 && s_hi > 0) && 10 * width <= reach;) {
      width *= 10;
      if (s_lo >= 0) {  // still rising at lo: the minimum is further back
        hi = lo;
        s_hi = s_lo;
        lo = -width;
        s_lo = slope(lo, f1);
      } else {  // still falling at hi
        lo = hi;
        s_lo = s_hi;
        hi = width;
        s_hi = slope(hi, f2);
      }
    }
    if (!(s_lo < 0 && s_hi > 0)) return c;
    int side = 0;
    for (int i = 0; i < 60 && hi - lo > 1e-15; ++i) {
      double mid = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
      if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
      Candidate fm;
      const double s_mid = slope(mid, fm);
      if (s_mid == 0) {
        lo = hi = mid;
        break;
      }
      if (s_mid < 0) {
        lo = mid;
        s_lo = s_mid;
        if (side == -1) s_hi *= 0.5;
        side = -1;
      } else {
        hi = mid;
        s_hi = s_mid;
        if (side == 1) s_lo *= 0.5;
        side = 1;
      }
      if (std::abs(s_mid) < 1e-14 * scale) {
        lo = hi = mid;
        break;
      }
    }
    const Candidate r = on_ridge(0.5 * (lo + hi));
    // The root is kept when f agrees to rounding: f cannot tell the two apart, the slope can.
    return r.f <= c.f + 64 * std::numeric_limits<double>::epsilon() * scale ? r : c;
  }

  // The least vector of the convex hull of a few points of the plane.
  static Eigen::Vector2d least_in_hull(const std::array<Eigen::Vector2d, 5>& p) {
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k) {
          const double a = cross(p[i], p[j]), b = cross(p[j], p[k]), c = cross(p[k], p[i]);
          if ((a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0)) {
            if (std::abs(a) + std::abs(b) + std::abs(c) > 0) return Eigen::Vector2d::Zero();
          }
        }
    Eigen::Vector2d best = p[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (p[i].squaredNorm() < best.squaredNorm()) best = p[i];
      for (std::size_t j = i + 1; j < n; ++j) {
        const Eigen::Vector2d e = p[j] - p[i];
        const double len2 = e.squaredNorm();
        if (!(len2 > 0)) continue;
        const double u = -p[i].dot(e) / len2;
        if (u <= 0 || u >= 1) continue;
        const Eigen::Vector2d q = p[i] + u * e;
        if (q.squaredNorm() < best.squaredNorm()) best = q;
      }
    }
    return best;
  }

 private:
  const ShapeGeometry& a_;
  const ShapeGeometry& b_;
  const Eigen::Isometry3d& ta_;
  const Eigen::Isometry3d& tb_;
};

// The best few candidates are refined: several basins are possible (a rim against an
// edge has two), the candidates' order says little about which holds the minimum.
constexpr std::size_t kRefined = 3;

}  // namespace

ContactPoint convex_contact(const ShapeGeometry& a, const Eigen::Isometry3d& pose_a,
                            const ShapeGeometry& b, const Eigen::Isometry3d& pose_b,
                            const Vector3d& hint) {
  bool exact = false;
  return convex_contact(a, pose_a, b, pose_b, hint, exact);
}

ContactPoint convex_contact(const ShapeGeometry& a, const Eigen::Isometry3d& pose_a,
                            const ShapeGeometry& b, const Eigen::Isometry3d& pose_b,
                            const Vector3d& hint, bool& certified_exact) {
  certified_exact = false;
  if (!has_support(a) || !has_support(b))
    throw std::invalid_argument("convex_contact: a triangle mesh, expected a convex primitive");
  const Overlap overlap(a, pose_a, b, pose_b);
  const Axes axes_a = axes_in(a, pose_a.linear());
  const Axes axes_b = axes_in(b, pose_b.linear());

  std::array<Candidate, kRefined> best;  // the least f first
  auto consider = [&](const Vector3d& axis, Origin origin) {
    for (const double sign : {1.0, -1.0}) {
      const Candidate c = overlap.at(sign * axis, origin);
      if (!(c.f < best.back().f)) continue;
      bool repeated = false;  // the same direction twice (a face normal and the centre line)
      for (const auto& kept : best)
        repeated = repeated || (std::isfinite(kept.f) && (kept.n - c.n).norm() < 1e-12);
      if (repeated) continue;
      std::size_t i = best.size() - 1;
      for (; i > 0 && c.f < best[i - 1].f; --i) best[i] = best[i - 1];
      best[i] = c;
    }
  };
  for (const auto& n : axes_a.faces) consider(n, Origin::face_of_a);
  for (const auto& n : axes_b.faces) consider(n, Origin::face_of_b);
  for (const auto& ea : axes_a.edges)
    for (const auto& eb : axes_b.edges) {
      const Vector3d n = ea.cross(eb);
      const double len = n.norm();
      if (len > 1e-9) consider(n / len, Origin::other);
    }
  if (hint.norm() > 0) consider(hint.normalized(), Origin::other);
  const Vector3d centres = pose_b.translation() - pose_a.translation();
  if (centres.norm() > 0) consider(centres.normalized(), Origin::other);
  if (best.front().f == std::numeric_limits<double>::infinity())
    consider(Vector3d::UnitZ(), Origin::other);  // two spheres at one centre

  // A refined direction replaces the best candidate only when it is lower by more than
  // rounding: where the minimum is flat along an arc (a rim on the edge of a face, the
  // pendulum's rod on its block) the refinement drifts along it by ~1e-8 rad for a gain
  // of nothing, and the candidate (the face normal) is the exact answer.
  Candidate least = best.front();
  // Two polytopes: the separating-axis set holds the exact minimiser (a face normal or
  // an edge-edge cross product), nothing to refine.
  const bool polytopes = (std::holds_alternative<BoxShape>(a) || std::holds_alternative<ConvexShape>(a)) &&
                         (std::holds_alternative<BoxShape>(b) || std::holds_alternative<ConvexShape>(b));
  auto rounding_of = [](const Candidate& c) {
    return 64 * std::numeric_limits<double>::epsilon() * (c.sa.norm() + c.sb.norm() + 1);
  };
  // A candidate certified exact, so that nothing is refined (a refined direction could
  // not be lower by more than rounding):
  //  - apart (f < 0): -f <= distance <= the distance of A's support point sa from B
  //    (or of sb from A; point_depth.h), equal when sa is A's nearest point to B;
  //  - penetrating (f > 0): every point of A must leave B, so the depth of A's support
  //    point in B (or of B's in A) bounds the depth from below (point_depth.h); it
  //    equals f when that point's nearest way out of the other shape is along n (a
  //    vertex, a rim or a cap in a face: the usual resting and landing contacts; a rim
  //    on a cylinder's side); against a box, the segment from it to the shape's far
  //    side bounds tighter.
  auto certify = [&](const Candidate& c) {
    if (!std::isfinite(c.f)) return false;
    if (c.f <= 0) {
      const double above = std::min(point_distance(b, pose_b.inverse() * c.sa),
                                    point_distance(a, pose_a.inverse() * c.sb));
      return above <= -c.f + rounding_of(c);
    }
    const Eigen::Isometry3d to_a = pose_a.inverse(), to_b = pose_b.inverse();
    double below = std::max(point_depth(b, to_b * c.sa), point_depth(a, to_a * c.sb));
    if (below >= c.f - rounding_of(c)) return true;
    // Against a box, the segment from that point to the shape's far side along -n
    // (both points of the shape) bounds tighter (point_depth.h).
    const auto* box_a = std::get_if<BoxShape>(&a);
    const auto* box_b = std::get_if<BoxShape>(&b);
    if (!box_a && !box_b) return false;
    const Candidate back = overlap.at(-c.n, Origin::other);  // A's far side, B's far side
    if (box_b) below = std::max(below, segment_depth(*box_b, to_b * c.sa, to_b * back.sa));
    if (box_a) below = std::max(below, segment_depth(*box_a, to_a * c.sb, to_a * back.sb));
    return below >= c.f - rounding_of(c);
  };
  // Two polytopes penetrating: the least candidate is the depth.  Apart, it is only the
  // widest gap along the axes (a vertex nearest to a vertex is along none of them), and
  // not refined: the caller's GJK distance decides then, unless the bound certifies it.
  bool certified = certify(least);
  certified_exact = certified || (polytopes && least.f > 0);
  certified = certified || polytopes;
  // A cylinder's side is a ridge of f, known in advance: its support jumps between the
  // two rims where n crosses the great circle across its axis, and a minimum against the
  // side lies on that circle, where a descent on the sphere zig-zags.  The minimum along
  // the circle, from the best candidate, is one more candidate (the first refined).
  for (int side = 0; side < 2 && !certified; ++side) {
    const ShapeGeometry& g = side == 0 ? a : b;
    if (!std::holds_alternative<CylinderShape>(g)) continue;
    const Vector3d axis = (side == 0 ? pose_a : pose_b).linear().col(2);
    const Candidate r = overlap.along_circle(least, axis, kRidgeReach);
    if (!(r.f < least.f - rounding_of(least))) continue;
    least = r;
    for (std::size_t i = best.size() - 1; i > 0; --i) best[i] = best[i - 1];
    best[0] = r;
    certified = certified_exact = certify(least);
  }
  // Apart, the minimum of f is unique (f < 0 only where n separates, and -f is concave
  // there: the distance is the maximum of -f over the unit ball), so a descent from the
  // best candidate finds it and the others need not be refined.
  const std::size_t refine_count = least.f < 0 ? 1 : kRefined;
  bool refined = false;
  for (std::size_t i = 0; i < refine_count; ++i) {
    const Candidate& c = best[i];
    if (certified || c.f == std::numeric_limits<double>::infinity()) continue;
    const Candidate r = overlap.refine(c, refined ? &least : nullptr);
    refined = true;
    if (r.f < least.f - rounding_of(least)) least = r;
  }

  ContactPoint p;
  p.distance = -least.f;
  p.normal = least.n;
  if (least.origin == Origin::face_of_a) {
    p.on_b = least.sb;
    p.on_a = p.on_b + least.f * least.n;
  } else {
    p.on_a = least.sa;
    p.on_b = p.on_a - least.f * least.n;
  }
  return p;
}

}  // namespace bondsim::geometry
