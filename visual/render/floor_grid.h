#pragma once
// The optional floor grid.  It is drawn on the viewer frame's horizontal plane just
// below the lowest point of the scene (the bottom of its bounding box, over the framing
// poses), not on a model-specific "ground": the viewer's y axis is up in every script
// (each system transform is written so), while the models disagree on which body or
// axis is the ground.  The grid is a square centred under the scene, about one bounding
// radius each way, with a 1-2-5 line spacing near a fifth of that radius.

#include <Eigen/Geometry>
#include <vector>

namespace bondsim::visual {

struct FloorGrid {
  double y_mm = 0.0;
  Eigen::Vector2d center_xz = Eigen::Vector2d::Zero();
  double half_size_mm = 1000.0;
  double spacing_mm = 100.0;
  Eigen::Vector3f color{0.6f, 0.6f, 0.6f};
};

// The grid under `box` (viewer frame).  It sits 0.2 % of the bounding radius below the
// box so that it never coincides with a body's bottom face (which would z-fight).
FloorGrid floor_grid_below(const Eigen::AlignedBox3d& box);

// Line segments of the grid: consecutive pairs of end points, viewer frame.
std::vector<Eigen::Vector3f> floor_grid_lines(const FloorGrid& grid);

// The 1-2-5 number nearest above `value` (> 0): 1, 2, 5, 10, 20, ...
double nice_step_at_least(double value);

}  // namespace bondsim::visual
