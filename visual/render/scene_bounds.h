#pragma once
// Where the scene is, for framing the default camera and placing the floor grid: the
// axis-aligned box (viewer frame, mm) around every rendered body at one pose or over
// all poses of a trajectory.  Each body's box is computed once in its own frame; at a
// pose only its eight corners are moved, so bounding a 625-frame trajectory costs
// microseconds, and the box is conservative (it contains every vertex).

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "visual/scene/scene.h"

namespace bondsim::visual {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

class SceneBounds {
 public:
  explicit SceneBounds(const Scene& scene);  // the bodies' boxes in their own frames

  // Grows `box` to hold every rendered body at `body_poses` (one per body, viewer frame).
  void extend(Eigen::AlignedBox3d& box, std::span<const Eigen::Isometry3d> body_poses) const;
  Eigen::AlignedBox3d at(std::span<const Eigen::Isometry3d> body_poses) const;

 private:
  std::vector<Eigen::AlignedBox3d> local_boxes_;  // empty box for bodies not drawn
};

// The sphere around a box: its centre and half its diagonal.  An empty box (a scene
// with nothing to draw) gives a unit sphere at the origin so a camera can still be made.
Sphere bounding_sphere(const Eigen::AlignedBox3d& box);

}  // namespace bondsim::visual
