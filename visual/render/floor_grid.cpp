#include "visual/render/floor_grid.h"

#include <cmath>
#include <stdexcept>

#include "visual/render/scene_bounds.h"

namespace bondsim::visual {

double nice_step_at_least(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) throw std::invalid_argument("grid step must be positive");
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0})
    if (mantissa * decade >= value * (1.0 - 1e-12)) return mantissa * decade;
  return 10.0 * decade;
}

FloorGrid floor_grid_below(const Eigen::AlignedBox3d& box) {
  const Sphere sphere = bounding_sphere(box);
  FloorGrid grid;
  grid.spacing_mm = nice_step_at_least(sphere.radius / 5.0);
  grid.half_size_mm = std::ceil(sphere.radius / grid.spacing_mm) * grid.spacing_mm;
  grid.center_xz = Eigen::Vector2d(sphere.center.x(), sphere.center.z());
  const double bottom = box.isEmpty() ? 0.0 : box.min().y();
  grid.y_mm = bottom - 0.002 * sphere.radius;
  return grid;
}

std::vector<Eigen::Vector3f> floor_grid_lines(const FloorGrid& grid) {
  if (!(grid.spacing_mm > 0.0) || !(grid.half_size_mm > 0.0))
    throw std::invalid_argument("floor grid needs a positive size and spacing");
  const auto steps = static_cast<int>(std::lround(grid.half_size_mm / grid.spacing_mm));
  if (steps < 1 || steps > 1000) throw std::invalid_argument("floor grid has too many lines");
  std::vector<Eigen::Vector3f> lines;
  lines.reserve(static_cast<std::size_t>(4 * (2 * steps + 1)));
  const double h = steps * grid.spacing_mm;
  const double cx = grid.center_xz.x(), cz = grid.center_xz.y();
  for (int i = -steps; i <= steps; ++i) {
    const double offset = i * grid.spacing_mm;
    // A line along z and one along x through each step.
    lines.emplace_back(Eigen::Vector3d(cx + offset, grid.y_mm, cz - h).cast<float>());
    lines.emplace_back(Eigen::Vector3d(cx + offset, grid.y_mm, cz + h).cast<float>());
    lines.emplace_back(Eigen::Vector3d(cx - h, grid.y_mm, cz + offset).cast<float>());
    lines.emplace_back(Eigen::Vector3d(cx + h, grid.y_mm, cz + offset).cast<float>());
  }
  return lines;
}

}  // namespace bondsim::visual
