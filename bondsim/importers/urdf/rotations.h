#pragma once
// The rotations the importer converts between: URDF's fixed-axis roll-pitch-yaw, the
// scene language's ZYZ Euler angles (degrees), and a rotation that carries +z onto a
// joint axis (the scene turns only about x, y or z of a joint's frame).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bondsim::importers::urdf {

// URDF <origin rpy="r p y">: R = Rz(y) Ry(p) Rx(r) (about the fixed axes x, y, z in turn).
Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw);

// (alpha, beta, gamma) in degrees with R = Rz(alpha) Ry(beta) Rz(gamma), beta in [0, 180].
Eigen::Vector3d zyz_euler_degrees(const Eigen::Matrix3d& R);

// A rotation A with A * +z = axis (unit): the identity for +z, a half turn about x for -z,
// else the shortest turn about z x axis.
Eigen::Matrix3d rotation_z_to(const Eigen::Vector3d& axis);

}  // namespace bondsim::importers::urdf
