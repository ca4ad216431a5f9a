#pragma once
// A script transform -> a rigid transform.  Steps compose in the order written, each in
// the frame the previous steps produced: "(shift x 150 euler 0 90 0)" moves the origin
// to x = 150, then turns about the moved axes.  The result maps coordinates in the
// item's (child's) frame to the frame it is placed in: p_parent = T * p_child.

#include <Eigen/Geometry>

#include "visual/script/ast.h"

namespace bondsim::visual {

// Rz(alpha) * Ry(beta) * Rz(gamma): the ZYZ Euler rotation about the moving axes
// (turn about z, then about the new y, then about the newest z).  Radians.
Eigen::Matrix3d euler_zyz(double alpha, double beta, double gamma);

Eigen::Isometry3d evaluate_transform(const ast::Transform& transform);

}  // namespace bondsim::visual
