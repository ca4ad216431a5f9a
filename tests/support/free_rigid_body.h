#pragma once
// The torque-free rigid body, the reference for the engine's free-body test:
//   Euler's equations in the body frame  I omega' + omega x (I omega) = 0,
//   orientation R' = R skew(omega) (body -> world), integrated with RK4
//   (tests/support/ode_rk4.h); and, for principal axes I1 < I2 < I3 and omega2(0) = 0,
//   the closed form with Jacobi elliptic functions (Landau & Lifshitz, Mechanics, sec. 37),
//   used by the tests to check the integration.
// Conserved: kinetic energy E = omega.I omega/2, |L| = |I omega|, and the world-frame
// angular momentum R I omega.  Spin close to the intermediate axis is unstable: omega2
// repeatedly reverses (the "tennis racket" flips).

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include "tests/support/ode_rk4.h"

namespace bondsim::testing {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

struct FreeRigidBody {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // body frame, kg m^2

  // State y = (omega[3], R column-major[9]).
  static OdeState pack(const Eigen::Vector3d& omega, const Eigen::Matrix3d& R) {
    OdeState y(12);
    y.head<3>() = omega;
    y.tail<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(R.data());
    return y;
  }
  static Eigen::Vector3d omega(const OdeState& y) { return y.head<3>(); }
  static Eigen::Matrix3d rotation(const OdeState& y) {
    return Eigen::Map<const Eigen::Matrix3d>(y.tail<9>().data());
  }

  OdeRhs rhs() const {
    const Eigen::Matrix3d I = inertia;
    const Eigen::Matrix3d Iinv = inertia.inverse();
    return [I, Iinv](double, const OdeState& y) {
      const Eigen::Vector3d w = omega(y);
      const Eigen::Matrix3d R = rotation(y);
      const Eigen::Vector3d dw = -Iinv * w.cross(I * w);
      const Eigen::Matrix3d dR = R * skew(w);
      return pack(dw, dR);
    };
  }
  double energy(const Eigen::Vector3d& w) const { return 0.5 * w.dot(inertia * w); }
  Eigen::Vector3d world_momentum(const Eigen::Vector3d& w, const Eigen::Matrix3d& R) const {
    return R * inertia * w;
  }
};

// Closed-form body angular velocity for principal moments I1 < I2 < I3 (diagonal inertia)
// from omega(0) = (w1, 0, w3), w1 > 0, w3 > 0, the general (non-separatrix) case.
struct EulerElliptic {
  double I1, I2, I3;
  double a1 = 0, a2 = 0, a3 = 0, rate = 0, modulus = 0;
  bool about_axis3 = true;  // L^2 > 2 E I2: omega3 never changes sign (the dn component)

  EulerElliptic(double i1, double i2, double i3, double w1, double w3) : I1(i1), I2(i2), I3(i3) {
    if (!(I1 < I2 && I2 < I3)) throw std::invalid_argument("EulerElliptic: need I1 < I2 < I3");
    if (!(w1 > 0.0 && w3 > 0.0)) throw std::invalid_argument("EulerElliptic: need w1, w3 > 0");
    const double E2 = I1 * w1 * w1 + I3 * w3 * w3;  // 2E
    const double L2 = I1 * I1 * w1 * w1 + I3 * I3 * w3 * w3;
    about_axis3 = L2 > E2 * I2;
    if (about_axis3) {
      a1 = std::sqrt((E2 * I3 - L2) / (I1 * (I3 - I1)));
      a2 = std::sqrt((E2 * I3 - L2) / (I2 * (I3 - I2)));
      a3 = std::sqrt((L2 - E2 * I1) / (I3 * (I3 - I1)));
      rate = std::sqrt((I3 - I2) * (L2 - E2 * I1) / (I1 * I2 * I3));
      modulus = std::sqrt((I2 - I1) * (E2 * I3 - L2) / ((I3 - I2) * (L2 - E2 * I1)));
    } else {
      a1 = std::sqrt((E2 * I3 - L2) / (I1 * (I3 - I1)));
      a2 = std::sqrt((L2 - E2 * I1) / (I2 * (I2 - I1)));
      a3 = std::sqrt((L2 - E2 * I1) / (I3 * (I3 - I1)));
      rate = std::sqrt((I2 - I1) * (E2 * I3 - L2) / (I1 * I2 * I3));
      modulus = std::sqrt((I3 - I2) * (L2 - E2 * I1) / ((I2 - I1) * (E2 * I3 - L2)));
    }
  }

  Eigen::Vector3d omega(double t) const {
    double cn = 0.0, dn = 0.0;
    const double sn = boost::math::jacobi_elliptic(modulus, rate * t, &cn, &dn);
    if (about_axis3) return {a1 * cn, a2 * sn, a3 * dn};
    return {a1 * dn, a2 * sn, a3 * cn};
  }
};

}  // namespace bondsim::testing
