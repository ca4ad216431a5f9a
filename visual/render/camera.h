#pragma once
// The camera model.  A perspective camera in the viewer frame (x right, y up, z out of
// the screen; millimetres), looking from `eye` at `target` with `up` upward.
//
// Azimuth and elevation follow VTK's camera (the paper's renderer): at 0/0 the camera
// sits on the +z side of the target looking down -z, which is the paper's "virtual
// screen" view that each script's system transform is written for.  Azimuth turns the
// camera about the viewer's y axis (positive: toward +x), elevation raises it toward
// +y.  The default distance fits the bounding sphere in the narrower field of view.

#include <Eigen/Geometry>
#include <optional>

#include "visual/render/scene_bounds.h"

namespace bondsim::visual {

struct Camera {
  Eigen::Vector3d eye{0.0, 0.0, 1.0};
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double fov_y_deg = 30.0;  // vertical field of view (VTK's default view angle)
  double near_mm = 0.1;
  double far_mm = 10000.0;

  // World (viewer frame) to camera: OpenGL convention, the camera looks down its -z.
  Eigen::Matrix4d view_matrix() const;
  // Camera to clip space, OpenGL convention (depth -1..1), for width/height `aspect`.
  Eigen::Matrix4d projection_matrix(double aspect) const;
};

struct CameraOptions {
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  std::optional<double> distance_mm;          // from the target; default: fit the scene
  std::optional<Eigen::Vector3d> target_mm;   // default: the bounding sphere's centre
  double fov_y_deg = 30.0;
};

// The camera for `options` around `bounds` in an image of width/height `aspect`.
// Throws std::invalid_argument for a non-positive distance or a field of view outside
// (0, 180) degrees.
Camera frame_camera(const Sphere& bounds, const CameraOptions& options, double aspect);

}  // namespace bondsim::visual
