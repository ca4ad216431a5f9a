#pragma once
// A planar double pendulum in generalized coordinates (Lagrange's equations written out
// by hand), the reference for the engine's double pendulum built from two 3D rigid bodies
// and two revolute joints.  Independent of tests/support/rigid_chain.h (whose generic
// Newton-Euler the tests check it against) and of the engine.
//
// Geometry: joints about z; link 1 pinned at the origin, link 2 pinned to link 1 at
// distance l1 along link 1's x axis.  q1 = angle of link 1 from the x axis, q2 = angle
// of link 2 relative to link 1 (both about +z).  Link i's centre of mass lies at lc_i
// along its own x axis; Izz_i is its moment of inertia about z through the centre of
// mass.  Gravity g acts along -y.
//
//   M(q) qdd + c(q, qd) + G(q) = tau   with (h = m2 l1 lc2)
//   M11 = Izz1 + Izz2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
//   M12 = Izz2 + m2 (lc2^2 + l1 lc2 cos q2),   M22 = Izz2 + m2 lc2^2
//   c1 = -h sin q2 (2 qd1 qd2 + qd2^2),        c2 = h sin q2 qd1^2
//   G1 = g ((m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1+q2)),  G2 = g m2 lc2 cos(q1+q2)

#include <cmath>

#include <Eigen/Dense>

#include "tests/support/ode_rk4.h"

namespace bondsim::testing {

struct DoublePendulum {
  double m1 = 1.0, m2 = 1.0;      // kg
  double l1 = 1.0;                // joint-to-joint length of link 1, m
  double lc1 = 0.5, lc2 = 0.5;    // centre-of-mass distances along each link, m
  double Izz1 = 1.0 / 12.0, Izz2 = 1.0 / 12.0;  // about the centre of mass, kg m^2
  double g = 9.81;                // m/s^2, along -y

  Eigen::Matrix2d mass_matrix(double q2) const {
    const double c2 = std::cos(q2);
    Eigen::Matrix2d M;
    M(0, 0) = Izz1 + Izz2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
    M(0, 1) = M(1, 0) = Izz2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    M(1, 1) = Izz2 + m2 * lc2 * lc2;
    return M;
  }
  Eigen::Vector2d bias(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = m2 * l1 * lc2 * std::sin(q[1]);
    const double c12 = std::cos(q[0] + q[1]);
    Eigen::Vector2d b;
    b[0] = -h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]) +
           g * ((m1 * lc1 + m2 * l1) * std::cos(q[0]) + m2 * lc2 * c12);
    b[1] = h * qd[0] * qd[0] + g * m2 * lc2 * c12;
    return b;
  }
  Eigen::Vector2d acceleration(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                               const Eigen::Vector2d& tau = Eigen::Vector2d::Zero()) const {
    return mass_matrix(q[1]).ldlt().solve(tau - bias(q, qd));
  }
  double energy(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double T = 0.5 * qd.dot(mass_matrix(q[1]) * qd);
    const double V = g * ((m1 * lc1 + m2 * l1) * std::sin(q[0]) + m2 * lc2 * std::sin(q[0] + q[1]));
    return T + V;
  }
  // Free motion (tau = 0) as a first-order system y = (q1, q2, qd1, qd2).
  OdeRhs rhs() const {
    return [this](double, const OdeState& y) {
      const Eigen::Vector2d q(y[0], y[1]), qd(y[2], y[3]);
      const Eigen::Vector2d qdd = acceleration(q, qd);
      OdeState dy(4);
      dy << qd[0], qd[1], qdd[0], qdd[1];
      return dy;
    };
  }
  // Positions of link 2's joint and of a point at distance s along link 2.
  Eigen::Vector2d elbow(const Eigen::Vector2d& q) const {
    return l1 * Eigen::Vector2d(std::cos(q[0]), std::sin(q[0]));
  }
  Eigen::Vector2d point_on_link2(const Eigen::Vector2d& q, double s) const {
    return elbow(q) + s * Eigen::Vector2d(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
  }
};

}  // namespace bondsim::testing
