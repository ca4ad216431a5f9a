#pragma once
// Independent reference for the ABB IRB 1600's direct kinematics, after the paper
// (Section 5.1): the Denavit-Hartenberg parameters of Table 3, the A matrices of Eq. 1
// written out literally, their product Eq. 2, and the drive motion of Eq. 3.  Nothing
// here uses the project's code; tests compare the scene script's probe against it.
//
// Units: mm and radians.  Table 3 (standard DH, A = Rz(theta) Tz(d) Tx(a) Rx(alpha)):
//   link  a    alpha   d    theta
//   1     L2   -pi/2   L1   theta1
//   2     L4   0       0    theta2 - pi/2
//   3     0    -pi/2   0    theta3
//   4     0    pi/2    L5   theta4
//   5     0    -pi/2   0    theta5
//   6     0    0       L6   theta6 + pi
// with L1 = 486.5, L2 = 150, L4 = 475, L5 = 600, L6 = 65 mm.
//
// Eq. 3: omega_i = -a_i pi^2/10 cos(pi t/10), hence q_i(t) = -a_i pi sin(pi t/10) with
// q(0) = 0; a1 = a4 = a6 = 1, a2 = 1/3, a3 = 2/9, a5 = 11.5/18.  (tests/support/
// irb1600_chain.h has the same motion for the dynamics under other names; the two
// headers can be included together.)

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Core>

namespace bondsim::testing {

inline constexpr double kIrb1600L1 = 486.5;
inline constexpr double kIrb1600L2 = 150.0;
inline constexpr double kIrb1600L4 = 475.0;
inline constexpr double kIrb1600L5 = 600.0;
inline constexpr double kIrb1600L6 = 65.0;

using Irb1600Angles = std::array<double, 6>;  // theta_1 .. theta_6, radians

// The generic standard-DH link transform Rz(theta) Tz(d) Tx(a) Rx(alpha).
inline Eigen::Matrix4d dh_link_transform(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return A;
}

struct DhRow {
  double a, alpha, d, theta_offset;
};

// Table 3, row i = 1..6.
inline DhRow irb1600_dh_row(int i) {
  constexpr double pi = std::numbers::pi;
  switch (i) {
    case 1: return {kIrb1600L2, -pi / 2, kIrb1600L1, 0.0};
    case 2: return {kIrb1600L4, 0.0, 0.0, -pi / 2};
    case 3: return {0.0, -pi / 2, 0.0, 0.0};
    case 4: return {0.0, pi / 2, kIrb1600L5, 0.0};
    case 5: return {0.0, -pi / 2, 0.0, 0.0};
    case 6: return {0.0, 0.0, kIrb1600L6, pi};
    default: throw std::out_of_range("IRB 1600 DH row: i must be 1..6");
  }
}

// Table 3 through the generic formula: A_i^{i-1}.
inline Eigen::Matrix4d irb1600_a_from_table(int i, double theta_i) {
  const DhRow r = irb1600_dh_row(i);
  return dh_link_transform(r.a, r.alpha, r.d, theta_i + r.theta_offset);
}

// Eq. 1 exactly as printed (c_i = cos theta_i, s_i = sin theta_i).
inline Eigen::Matrix4d irb1600_a_eq1(int i, double theta_i) {
  const double c = std::cos(theta_i), s = std::sin(theta_i);
  const double L1 = kIrb1600L1, L2 = kIrb1600L2, L4 = kIrb1600L4, L5 = kIrb1600L5,
               L6 = kIrb1600L6;
  Eigen::Matrix4d A;
  switch (i) {
    case 1:
      A << c, 0, -s, L2 * c,  //
          s, 0, c, L2 * s,    //
          0, -1, 0, L1,       //
          0, 0, 0, 1;
      break;
    case 2:
      A << +s, c, 0, L4 * s,  //
          -c, s, 0, -L4 * c,  //
          0, 0, 1, 0,         //
          0, 0, 0, 1;
      break;
    case 3:
      A << c, 0, -s, 0,  //
          s, 0, c, 0,    //
          0, -1, 0, 0,   //
          0, 0, 0, 1;
      break;
    case 4:
      A << c, 0, s, 0,  //
          s, 0, -c, 0,  //
          0, 1, 0, L5,  //
          0, 0, 0, 1;
      break;
    case 5:
      A << c, 0, -s, 0,  //
          s, 0, c, 0,    //
          0, -1, 0, 0,   //
          0, 0, 0, 1;
      break;
    case 6:
      A << -c, s, 0, 0,  //
          -s, -c, 0, 0,  //
          0, 0, 1, L6,   //
          0, 0, 0, 1;
      break;
    default: throw std::out_of_range("IRB 1600 Eq. 1: i must be 1..6");
  }
  return A;
}

// Eq. 2: A_6^0 = A_1^0 A_2^1 ... A_6^5 (from Eq. 1).
inline Eigen::Matrix4d irb1600_forward(const Irb1600Angles& theta) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 1; i <= 6; ++i) T = T * irb1600_a_eq1(i, theta[static_cast<std::size_t>(i - 1)]);
  return T;
}

// (p_X, p_Y, p_Z) of Eq. 2: the flange centre in the base frame 0, mm.
inline Eigen::Vector3d irb1600_tip(const Irb1600Angles& theta) {
  return irb1600_forward(theta).block<3, 1>(0, 3);
}

// a_i of Eq. 3, i = 1..6.
inline double irb1600_eq3_coefficient(int i) {
  constexpr std::array<double, 6> a = {1.0, 1.0 / 3.0, 2.0 / 9.0, 1.0, 11.5 / 18.0, 1.0};
  if (i < 1 || i > 6) throw std::out_of_range("Eq. 3: i must be 1..6");
  return a[static_cast<std::size_t>(i - 1)];
}

// omega_i(t) of Eq. 3, rad/s.
inline double irb1600_eq3_omega(int i, double t) {
  constexpr double pi = std::numbers::pi;
  return -irb1600_eq3_coefficient(i) * pi * pi / 10.0 * std::cos(pi * t / 10.0);
}

// q_i(t), the integral of omega_i from q_i(0) = 0, rad.
inline double irb1600_eq3_angle(int i, double t) {
  constexpr double pi = std::numbers::pi;
  return -irb1600_eq3_coefficient(i) * pi * std::sin(pi * t / 10.0);
}

inline Irb1600Angles irb1600_eq3_angles(double t) {
  Irb1600Angles q{};
  for (int i = 1; i <= 6; ++i) q[static_cast<std::size_t>(i - 1)] = irb1600_eq3_angle(i, t);
  return q;
}

}  // namespace bondsim::testing
