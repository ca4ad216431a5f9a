#pragma once
// Geometry and checks shared by the rendering tests, written independently of the
// renderer and of visual/mesh: a box mesh, a pinhole projection, and a hue test.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <algorithm>
#include <vector>

#include "visual/image/image.h"
#include "visual/render/camera.h"
#include "visual/scene/scene.h"

namespace bondsim::visual::test {

// An axis-aligned box from `lo` to `hi`, flat normals, counter-clockwise outside.
inline Mesh box_mesh(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh mesh;
  // Each face: outward normal and four corners counter-clockwise seen from outside.
  const auto face = [&](const Eigen::Vector3f& n, std::array<Eigen::Vector3f, 4> c) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (const auto& p : c) {
      mesh.positions.push_back(p);
      mesh.normals.push_back(n);
    }
    for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  };
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  face({1, 0, 0}, {{{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}});
  face({-1, 0, 0}, {{{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}}});
  face({0, 1, 0}, {{{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}}});
  face({0, -1, 0}, {{{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}});
  face({0, 0, 1}, {{{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}});
  face({0, 0, -1}, {{{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}}});
  return mesh;
}

// Pixel (column, row from the top) where a pinhole camera with the Camera's eye,
// target, up and vertical field of view sees `p`: a direct derivation, not the
// renderer's 4x4 matrices.  Returns false if p is behind the camera.
inline bool project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3d& p,
                             Eigen::Vector2d& pixel) {
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d side = forward.cross(camera.up).normalized();
  const Eigen::Vector3d upward = side.cross(forward);
  const Eigen::Vector3d d = p - camera.eye;
  const double depth = forward.dot(d);
  if (depth <= 0.0) return false;
  // Pixels per unit of image-plane coordinate at distance 1.
  const double focal = 0.5 * height / std::tan(0.5 * camera.fov_y_deg * std::numbers::pi / 180.0);
  pixel.x() = 0.5 * width + focal * side.dot(d) / depth;
  pixel.y() = 0.5 * height - focal * upward.dot(d) / depth;
  return true;
}

// Hue in degrees [0, 360) and saturation (max-min)/max of an RGB pixel.
inline double hue_deg(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  if (mx - mn <= 0.0) return 0.0;
  double h;
  if (mx == r) h = 60.0 * std::fmod((g - b) / (mx - mn), 6.0);
  else if (mx == g) h = 60.0 * ((b - r) / (mx - mn) + 2.0);
  else h = 60.0 * ((r - g) / (mx - mn) + 4.0);
  return h < 0.0 ? h + 360.0 : h;
}
inline double saturation(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  return mx > 0.0 ? (mx - mn) / mx : 0.0;
}
inline double hue_distance_deg(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

// True if the pixel has the hue of `color` (shading scales a colour and the white
// highlight adds grey; neither changes hue) and is clearly coloured, not background.
inline bool has_hue_of(const Image& image, int x, int y, const Eigen::Vector3f& color,
                       double tolerance_deg = 8.0) {
  const auto px = image.pixel(x, y);
  const double r = px[0], g = px[1], b = px[2];
  return saturation(r, g, b) > 0.5 &&
         hue_distance_deg(hue_deg(r, g, b), hue_deg(color.x(), color.y(), color.z())) <= tolerance_deg;
}

inline bool is_color(const Image& image, int x, int y, const Eigen::Vector3f& color, int tolerance = 1) {
  const auto px = image.pixel(x, y);
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(px[static_cast<std::size_t>(c)]) - int(std::lround(color[c] * 255.0f))) > tolerance)
      return false;
  return true;
}

}  // namespace bondsim::visual::test

namespace bondsim::visual::test {

// Area and perimeter (pixels) of the convex hull of projected points: the silhouette of
// a convex body such as a box.  Andrew's monotone chain.
struct Silhouette {
  double area = 0.0;
  double perimeter = 0.0;
};
inline Silhouette convex_silhouette(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  Silhouette s;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    s.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    s.perimeter += (b - a).norm();
  }
  s.area = std::fabs(s.area);
  return s;
}

}  // namespace bondsim::visual::test
