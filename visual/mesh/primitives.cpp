#include "visual/mesh/primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "visual/mesh/polygon.h"

namespace bondsim::visual {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

class Builder {
 public:
  std::uint32_t vertex(const Vector3d& p, const Vector3d& n) {
    mesh_.positions.push_back(p.cast<float>());
    mesh_.normals.push_back(n.normalized().cast<float>());
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
  }
  // A flat convex polygon, counter-clockwise seen from where n points.
  void flat_fan(const std::vector<Vector3d>& corners, const Vector3d& n) {
    const std::uint32_t first = vertex(corners[0], n);
    std::uint32_t prev = vertex(corners[1], n);
    for (std::size_t i = 2; i < corners.size(); ++i) {
      const std::uint32_t cur = vertex(corners[i], n);
      triangle(first, prev, cur);
      prev = cur;
    }
  }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

// Corner i of n around the axis; i is taken modulo n so that every use of a corner
// computes bit-identical coordinates (the mesh closes exactly, not only to rounding).
Vector3d ring_dir(int i, int n) {
  const double a = 2.0 * std::numbers::pi * (i % n) / n;
  return {std::cos(a), std::sin(a), 0.0};
}

// Side of a cylinder or frustum between radius r0 at z = 0 and r1 at z = l, plus caps.
Mesh make_round(double r0, double r1, double l, int n) {
  if (n < 3) throw std::invalid_argument("resolution " + std::to_string(n) + ", at least 3 needed");
  Builder b;
  // The outward normal of a frustum's side leans toward the narrow end by the slope.
  const double slope = (r0 - r1) / l;
  for (int i = 0; i < n; ++i) {
    const Vector3d d0 = ring_dir(i, n), d1 = ring_dir(i + 1, n);
    const Vector3d n0 = d0 + Vector3d(0, 0, slope), n1 = d1 + Vector3d(0, 0, slope);
    const auto a = b.vertex(r0 * d0, n0);
    const auto c = b.vertex(r0 * d1, n1);
    if (r1 > 0.0) {
      const auto a1 = b.vertex(r1 * d0 + Vector3d(0, 0, l), n0);
      const auto c1 = b.vertex(r1 * d1 + Vector3d(0, 0, l), n1);
      b.triangle(a, c, c1);
      b.triangle(a, c1, a1);
    } else {
      // One apex vertex per facet, with the facet's middle normal, so the point is not
      // shaded as if all facets met in one direction.
      const Vector3d mid = ring_dir(2 * i + 1, 2 * n) + Vector3d(0, 0, slope);
      const auto apex = b.vertex(Vector3d(0, 0, l), mid);
      b.triangle(a, c, apex);
    }
  }
  std::vector<Vector3d> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(r0 * ring_dir(n - i, n));  // clockwise from +z: faces -z
    top.push_back(r1 * ring_dir(i, n) + Vector3d(0, 0, l));
  }
  b.flat_fan(bottom, Vector3d(0, 0, -1));
  if (r1 > 0.0) b.flat_fan(top, Vector3d(0, 0, 1));
  return b.take();
}

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " must be positive");
}

}  // namespace

Mesh make_box(const Vector3d& s) {
  require_positive(s.minCoeff(), "box size");
  Builder b;
  const double x = s.x(), y = s.y(), z = s.z();
  b.flat_fan({{0, 0, 0}, {0, y, 0}, {x, y, 0}, {x, 0, 0}}, {0, 0, -1});
  b.flat_fan({{0, 0, z}, {x, 0, z}, {x, y, z}, {0, y, z}}, {0, 0, 1});
  b.flat_fan({{0, 0, 0}, {x, 0, 0}, {x, 0, z}, {0, 0, z}}, {0, -1, 0});
  b.flat_fan({{0, y, 0}, {0, y, z}, {x, y, z}, {x, y, 0}}, {0, 1, 0});
  b.flat_fan({{0, 0, 0}, {0, 0, z}, {0, y, z}, {0, y, 0}}, {-1, 0, 0});
  b.flat_fan({{x, 0, 0}, {x, y, 0}, {x, y, z}, {x, 0, z}}, {1, 0, 0});
  return b.take();
}

Mesh make_cylinder(double diameter, double length, int resolution) {
  require_positive(diameter, "cylinder diameter");
  require_positive(length, "cylinder length");
  return make_round(diameter / 2, diameter / 2, length, resolution);
}

Mesh make_cone(double base_diameter, double top_diameter, double length, int resolution) {
  require_positive(base_diameter, "cone diameter");
  require_positive(length, "cone length");
  if (top_diameter < 0.0) throw std::invalid_argument("cone top diameter must be >= 0");
  return make_round(base_diameter / 2, top_diameter / 2, length, resolution);
}

Mesh make_sphere(double diameter, int resolution) {
  require_positive(diameter, "sphere diameter");
  if (resolution < 3)
    throw std::invalid_argument("resolution " + std::to_string(resolution) + ", at least 3 needed");
  const int around = resolution;
  const int rings = std::max(2, resolution / 2);  // latitude bands pole to pole
  const double r = diameter / 2;
  Builder b;
  auto point = [&](int ring, int seg) {
    // The poles exactly, not sin(pi) ~ 1e-16 off the axis.
    if (ring == 0) return Vector3d(0, 0, 1);
    if (ring == rings) return Vector3d(0, 0, -1);
    const double polar = std::numbers::pi * ring / rings;
    const double az = 2.0 * std::numbers::pi * seg / around;
    return Vector3d(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az),
                    std::cos(polar));
  };
  // Rows of vertices; the poles are one vertex per facet (its own normal is exact).
  std::vector<std::vector<std::uint32_t>> row(static_cast<std::size_t>(rings + 1));
  for (int ring = 0; ring <= rings; ++ring)
    for (int seg = 0; seg < around; ++seg) {
      const Vector3d u = point(ring, seg);
      row[static_cast<std::size_t>(ring)].push_back(b.vertex(r * u, u));
    }
  for (int ring = 0; ring < rings; ++ring)
    for (int seg = 0; seg < around; ++seg) {
      const int next = (seg + 1) % around;
      const auto& up = row[static_cast<std::size_t>(ring)];
      const auto& dn = row[static_cast<std::size_t>(ring + 1)];
      const auto s = static_cast<std::size_t>(seg), t = static_cast<std::size_t>(next);
      if (ring != 0) b.triangle(up[s], dn[s], up[t]);
      if (ring != rings - 1) b.triangle(up[t], dn[s], dn[t]);
    }
  return b.take();
}

Mesh make_prism(const std::vector<Eigen::Vector2d>& polygon_in, double length) {
  require_positive(length, "prism length");
  check_simple_polygon(polygon_in);
  std::vector<Eigen::Vector2d> polygon = polygon_in;
  if (signed_area2(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
  const auto caps = triangulate_polygon(polygon);
  Builder b;
  const std::size_t n = polygon.size();
  auto at = [&](std::size_t i, double z) { return Vector3d(polygon[i].x(), polygon[i].y(), z); };
  for (const auto& t : caps) {
    const auto i = static_cast<std::size_t>(t[0]), j = static_cast<std::size_t>(t[1]),
               k = static_cast<std::size_t>(t[2]);
    const Vector3d up(0, 0, 1);
    b.triangle(b.vertex(at(i, length), up), b.vertex(at(j, length), up), b.vertex(at(k, length), up));
    b.triangle(b.vertex(at(i, 0), -up), b.vertex(at(k, 0), -up), b.vertex(at(j, 0), -up));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Eigen::Vector2d e = polygon[j] - polygon[i];
    const Vector3d out(e.y(), -e.x(), 0.0);  // right of a CCW edge is outside
    b.flat_fan({at(i, 0), at(j, 0), at(j, length), at(i, length)}, out);
  }
  return b.take();
}

Mesh make_module(const std::vector<Vector3d>& vertices, const std::vector<std::vector<int>>& faces) {
  Builder b;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    if (face.size() < 3)
      throw std::invalid_argument("face " + std::to_string(f + 1) + " has fewer than 3 vertices");
    std::vector<Vector3d> corners;
    for (const int i : face) {
      if (i < 0 || static_cast<std::size_t>(i) >= vertices.size())
        throw std::invalid_argument("face " + std::to_string(f + 1) + " names vertex " +
                                    std::to_string(i) + " of " + std::to_string(vertices.size()));
      corners.push_back(vertices[static_cast<std::size_t>(i)]);
    }
    // Newell's normal: the area vector of a planar polygon, robust to collinear corners.
    Vector3d n = Vector3d::Zero();
    for (std::size_t i = 0; i < corners.size(); ++i) n += corners[i].cross(corners[(i + 1) % corners.size()]);
    const double scale = std::max(1.0, corners[0].norm());
    if (n.norm() <= 1e-12 * scale * scale)
      throw std::invalid_argument("face " + std::to_string(f + 1) + " has no area");
    b.flat_fan(corners, n);
  }
  return b.take();
}

}  // namespace bondsim::visual
