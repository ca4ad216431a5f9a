#pragma once
// A CollisionShape as an FCL collision geometry, built once: primitives as FCL's exact
// shapes (box, sphere, cylinder, cone, convex), meshes as bounding-volume hierarchies of
// oriented boxes with swept spheres (OBBRSS, FCL's choice for both distance and
// collision).  Nothing here depends on a pose.

#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "geometry/collision/collision_shape.h"

namespace bondsim::geometry {

struct FclShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // shape frame in the body frame
  bool is_mesh = false;
  std::string source;
  ShapeGeometry exact;  // the shape as plain data, for the support-function queries
};

// Throws std::invalid_argument for geometry FCL cannot hold (a non-positive size, a
// mesh or convex shape with no faces or an index out of range).
FclShape make_fcl_shape(const CollisionShape& shape);

}  // namespace bondsim::geometry
