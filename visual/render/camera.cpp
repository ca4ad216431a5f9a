#include "visual/render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bondsim::visual {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d back = (eye - target).normalized();     // camera +z
  const Eigen::Vector3d right = up.cross(back).normalized();    // camera +x
  const Eigen::Vector3d true_up = back.cross(right);            // camera +y
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = back.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = -back.dot(eye);
  return view;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double f = 1.0 / std::tan(0.5 * radians(fov_y_deg));
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far_mm + near_mm) / (near_mm - far_mm);
  projection(2, 3) = 2.0 * far_mm * near_mm / (near_mm - far_mm);
  projection(3, 2) = -1.0;
  return projection;
}

Camera frame_camera(const Sphere& bounds, const CameraOptions& options, double aspect) {
  if (!(options.fov_y_deg > 0.0 && options.fov_y_deg < 180.0))
    throw std::invalid_argument("camera field of view must be in (0, 180) degrees");
  if (!(aspect > 0.0)) throw std::invalid_argument("image aspect ratio must be positive");
  if (options.distance_mm && !(*options.distance_mm > 0.0))
    throw std::invalid_argument("camera distance must be positive");

  Camera camera;
  camera.fov_y_deg = options.fov_y_deg;
  camera.target = options.target_mm.value_or(bounds.center);

  const double az = radians(options.azimuth_deg);
  const double el = radians(options.elevation_deg);
  // Unit vector from the target to the eye, and its derivative in elevation, which is
  // perpendicular to it at every elevation (so straight up/down views still have an up).
  const Eigen::Vector3d toward_eye(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  camera.up = Eigen::Vector3d(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el));

  // Everything to be seen lies within `reach` of the target.
  const double reach = (bounds.center - camera.target).norm() + bounds.radius;
  const double half_fov_y = 0.5 * radians(options.fov_y_deg);
  const double half_fov_x = std::atan(std::tan(half_fov_y) * aspect);
  const double half_fov = std::min(half_fov_y, half_fov_x);
  const double distance = options.distance_mm.value_or(reach / std::sin(half_fov));
  camera.eye = camera.target + distance * toward_eye;

  // Clip planes with room for the floor grid, which reaches out to about sqrt(3)
  // radii from the centre (floor_grid.h); 24-bit depth keeps 1/100 of the distance
  // as the nearest plane comfortably precise.
  const double depth_reach = 2.0 * reach;
  camera.near_mm = std::max(distance - depth_reach, distance / 100.0);
  camera.far_mm = distance + depth_reach;
  return camera;
}

}  // namespace bondsim::visual
