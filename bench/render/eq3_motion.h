#pragma once
// The paper's Eq. 3 drive of the IRB 1600, integrated: with q_i(0) = 0,
//   omega_i = -a_i (pi^2 / 10) cos(pi t / 10)  =>  q_i(t) = -a_i pi sin(pi t / 10)  [rad]
// a1 = a4 = a6 = 1, a2 = 1/3, a3 = 2/9, a5 = 11.5/18 (at t = 5 s: -180, -60, -40, -180,
// -115, -180 degrees, the paper's end pose).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>

namespace bondsim::bench {

inline Eigen::VectorXd eq3_pose(double t) {
  constexpr std::array<double, 6> a = {1.0, 1.0 / 3.0, 2.0 / 9.0, 1.0, 11.5 / 18.0, 1.0};
  Eigen::VectorXd q(6);
  for (int i = 0; i < 6; ++i)
    q[i] = -a[static_cast<std::size_t>(i)] * std::numbers::pi * std::sin(std::numbers::pi * t / 10.0);
  return q;
}

}  // namespace bondsim::bench
