#pragma once
// The ABB IRB 1600 as a revolute chain (tests/support/rigid_chain.h) with the joint
// geometry of the paper's Table 4 (scene script): joint 1 about z at the origin, joint 2
// about y at (150, 0, 486.5) mm, joint 3 about y 475 mm above joint 2, joint 4 about x
// 600 mm ahead of joint 3, joints 5 (y) and 6 (x) at the wrist centre; the flange point
// (the script's probe) 65 mm along x from the wrist centre, in link 6.
// And the paper's drive motion, Eq. 3, with its second derivative, which the inverse
// dynamics needs:  omega_i = -a_i pi^2/10 cos(pi t/10), so
//   q_i = -a_i pi sin(pi t/10),  qdd_i = a_i pi^3/100 sin(pi t/10)      (q_i(0) = 0),
// a = (1, 1/3, 2/9, 1, 11.5/18, 1).  (tests/support/irb1600_dh.h has q and omega too, for
// the kinematics; tests/multibody/test_ref_irb1600_chain.cpp checks both agree.)
//
// Link masses and inertias are not fixed here: the model computes them from the
// project's part meshes, and the torque test reads them back (`bondsim info --json`)
// and fills them in with irb1600_set_link.

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "tests/support/rigid_chain.h"

namespace bondsim::testing {

inline constexpr std::array<double, 6> kIrb1600Eq3Amplitude = {1.0, 1.0 / 3.0, 2.0 / 9.0,
                                                               1.0, 11.5 / 18.0, 1.0};

// Eq. 3 and its integral and derivative, joint i = 1..6.
inline double irb1600_eq3_q(int i, double t) {
  return -kIrb1600Eq3Amplitude.at(static_cast<std::size_t>(i - 1)) * std::numbers::pi *
         std::sin(std::numbers::pi * t / 10.0);
}
inline double irb1600_eq3_qd(int i, double t) {
  constexpr double pi = std::numbers::pi;
  return -kIrb1600Eq3Amplitude.at(static_cast<std::size_t>(i - 1)) * pi * pi / 10.0 *
         std::cos(pi * t / 10.0);
}
inline double irb1600_eq3_qdd(int i, double t) {
  constexpr double pi = std::numbers::pi;
  return kIrb1600Eq3Amplitude.at(static_cast<std::size_t>(i - 1)) * pi * pi * pi / 100.0 *
         std::sin(pi * t / 10.0);
}
inline Eigen::VectorXd irb1600_eq3_q(double t) {
  Eigen::VectorXd v(6);
  for (int i = 1; i <= 6; ++i) v[i - 1] = irb1600_eq3_q(i, t);
  return v;
}
inline Eigen::VectorXd irb1600_eq3_qd(double t) {
  Eigen::VectorXd v(6);
  for (int i = 1; i <= 6; ++i) v[i - 1] = irb1600_eq3_qd(i, t);
  return v;
}
inline Eigen::VectorXd irb1600_eq3_qdd(double t) {
  Eigen::VectorXd v(6);
  for (int i = 1; i <= 6; ++i) v[i - 1] = irb1600_eq3_qdd(i, t);
  return v;
}

// Joint origins relative to the previous joint (Table 4), metres; the flange point in
// link 6's frame.
inline const Eigen::Vector3d kIrb1600FlangeInLink6{0.065, 0.0, 0.0};

// The chain with zero masses; set each link's inertial data with irb1600_set_link.
inline RevoluteChain irb1600_chain(double gravity_mps2 = 9.81) {
  RevoluteChain c;
  c.gravity = Eigen::Vector3d(0.0, 0.0, -gravity_mps2);
  const Eigen::Vector3d offsets[6] = {{0.0, 0.0, 0.0},   {0.150, 0.0, 0.4865}, {0.0, 0.0, 0.475},
                                      {0.600, 0.0, 0.0}, {0.0, 0.0, 0.0},      {0.0, 0.0, 0.0}};
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int i = 0; i < 6; ++i) {
    RevoluteLink L;
    L.parent = i - 1;
    L.offset = offsets[i];
    L.axis = axes[i];
    c.links.push_back(L);
  }
  return c;
}

// Link `joint` (1..6): mass, COM in its joint frame (base axes at the zero pose), inertia
// about the COM in the same axes.
inline void irb1600_set_link(RevoluteChain& chain, int joint, double mass,
                             const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
  RevoluteLink& L = chain.links.at(static_cast<std::size_t>(joint - 1));
  L.mass = mass;
  L.com = com;
  L.inertia = inertia;
}

// Flange point (the probe) in base coordinates, m.
inline Eigen::Vector3d irb1600_flange(const RevoluteChain& chain, const Eigen::VectorXd& q) {
  return chain_point(chain, q, 5, kIrb1600FlangeInLink6);
}

}  // namespace bondsim::testing
