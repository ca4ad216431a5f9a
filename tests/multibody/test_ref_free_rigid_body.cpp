// The torque-free rigid body reference (tests/support/free_rigid_body.h): RK4 against the
// Jacobi-elliptic closed form, the conserved quantities, and the intermediate-axis flips.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/free_rigid_body.h"
#include "tests/support/ode_rk4.h"

namespace bt = bondsim::testing;

namespace {
bt::FreeRigidBody body(double i1, double i2, double i3) {
  bt::FreeRigidBody b;
  b.inertia = Eigen::Vector3d(i1, i2, i3).asDiagonal();
  return b;
}
}  // namespace

TEST(ReferenceFreeRigidBody, RungeKuttaMatchesEllipticClosedForm) {
  const double I1 = 1.0, I2 = 2.0, I3 = 3.0;
  const bt::FreeRigidBody b = body(I1, I2, I3);
  // Both regimes: L^2 > 2 E I2 (nutation about axis 3) and L^2 < 2 E I2 (about axis 1).
  for (auto [w1, w3] : {std::pair{1.0, 2.0}, std::pair{3.0, 0.5}, std::pair{2.0, 1.2}}) {
    const bt::EulerElliptic exact(I1, I2, I3, w1, w3);
    const bt::OdeState y0 = bt::FreeRigidBody::pack({w1, 0.0, w3}, Eigen::Matrix3d::Identity());
    // Every 0.5 s over 10 s, with steps of 1e-3 s and 5e-4 s: their difference / 15 is
    // the Richardson estimate of the finer run's error.
    std::vector<Eigen::Vector3d> coarse, fine;
    bt::rk4_sample(b.rhs(), 0.0, y0, 0.5, 20, 500,
                   [&](double, const bt::OdeState& y) { coarse.push_back(bt::FreeRigidBody::omega(y)); });
    bt::rk4_sample(b.rhs(), 0.0, y0, 0.5, 20, 1000,
                   [&](double, const bt::OdeState& y) { fine.push_back(bt::FreeRigidBody::omega(y)); });
    for (std::size_t k = 0; k < fine.size(); ++k) {
      const double t = 0.5 * static_cast<double>(k);
      ASSERT_LT((fine[k] - coarse[k]).lpNorm<Eigen::Infinity>() / 15.0, 1e-11);
      // Boost's Jacobi elliptic functions are accurate to a few ulp; the RK4 error is
      // bounded above; 1e-10 rad/s on O(1) rad/s.
      EXPECT_LT((fine[k] - exact.omega(t)).lpNorm<Eigen::Infinity>(), 1e-10)
          << "w1 " << w1 << " w3 " << w3 << " t " << t;
    }
  }
}

TEST(ReferenceFreeRigidBody, ConservesEnergyMomentumAndOrthonormality) {
  const bt::FreeRigidBody b = body(0.4, 1.1, 1.7);
  const Eigen::Vector3d w0(0.3, 5.0, -0.2);
  const bt::OdeState y0 = bt::FreeRigidBody::pack(w0, Eigen::Matrix3d::Identity());
  const auto r = bt::rk4_richardson(b.rhs(), 0.0, y0, 10.0, 40000);
  const Eigen::Vector3d w = bt::FreeRigidBody::omega(r.value);
  const Eigen::Matrix3d R = bt::FreeRigidBody::rotation(r.value);
  // RK4 with 2.5e-4 s steps on rates of O(5) rad/s: each invariant drifts by < 1e-10 of
  // its size over 10 s (measured ~1e-13), and RK4 does not preserve them exactly, so
  // this is a real check of the right-hand side, not an identity.
  EXPECT_NEAR(b.energy(w), b.energy(w0), 1e-10 * b.energy(w0));
  EXPECT_NEAR((b.inertia * w).norm(), (b.inertia * w0).norm(), 1e-10 * (b.inertia * w0).norm());
  EXPECT_LT((b.world_momentum(w, R) - b.world_momentum(w0, Eigen::Matrix3d::Identity())).norm(),
            1e-9 * (b.inertia * w0).norm());
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(ReferenceFreeRigidBody, IntermediateAxisSpinFlips) {
  // Spin about the intermediate axis with a 1e-3 disturbance: omega2 reverses again and
  // again (the tennis-racket theorem), while a spin about the largest axis stays put.
  const bt::FreeRigidBody b = body(1.0, 2.0, 3.0);
  auto count_reversals = [&](const Eigen::Vector3d& w0, int axis) {
    int reversals = 0;
    double previous = w0[axis];
    bt::rk4_sample(b.rhs(), 0.0, bt::FreeRigidBody::pack(w0, Eigen::Matrix3d::Identity()), 0.01,
                   3000, 10, [&](double, const bt::OdeState& y) {
                     const double now = y[axis];
                     if (now * previous < 0.0) ++reversals;
                     previous = now;
                   });
    return reversals;
  };
  EXPECT_GE(count_reversals({1e-3, 2.0, 1e-3}, 1), 2);
  EXPECT_EQ(count_reversals({1e-3, 1e-3, 2.0}, 2), 0);
}
