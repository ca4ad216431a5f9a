#pragma once
// One point of contact between two bodies, as the contact queries return it, the CLI
// prints it and the protocol carries it: plain data, no FCL.

#include <Eigen/Core>

namespace bondsim::geometry {

struct ContactPoint {
  double distance = 0;  // signed, script units (mm); < 0 when the bodies penetrate
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero();    // witness point on body A, script root frame, mm
  Eigen::Vector3d on_b = Eigen::Vector3d::Zero();    // witness point on body B
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); // unit, from A towards B
};

}  // namespace bondsim::geometry
