// The exact pinned-rod solution (tests/support/pinned_rod.h: energy integral by
// Gauss-Legendre after a singularity-removing substitution, inverted by Newton) against an
// RK4 solution of the ODE (tests/support/ode_rk4.h), and the paper's contact times.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/ode_rk4.h"
#include "tests/support/pinned_rod.h"

namespace bt = bondsim::testing;

namespace {
bt::OdeRhs rod_rhs(const bt::PinnedRod& rod) {
  return [rod](double, const bt::OdeState& y) {
    bt::OdeState dy(2);
    dy << y[1], rod.angular_acceleration(y[0]);
    return dy;
  };
}
}  // namespace

TEST(ReferencePinnedRod, QuadratureAgreesWithRungeKutta) {
  const bt::PinnedRod rod;
  const bt::OdeState y0 = bt::OdeState::Zero(2);
  for (double t : {0.01, 0.05, 0.1, 0.14919, 0.15410, 0.2, 0.3}) {
    const auto rk = bt::rk4_richardson(rod_rhs(rod), 0.0, y0, t, 4000);
    // The Richardson estimate bounds the RK4 error (steps <= 7.5e-5 s: ~1e-15 rad).
    ASSERT_LT(rk.error, 1e-13);
    // 30-point Gauss-Legendre on an analytic integrand and the Newton inversion are good
    // to ~1e-14 rad.
    EXPECT_NEAR(rod.angle_at(t), rk.value[0], 1e-12) << "t = " << t;
    // theta' from energy at the quadrature's angle matches the integrated velocity.
    EXPECT_NEAR(rod.angular_velocity(rod.angle_at(t)), rk.value[1], 1e-11) << "t = " << t;
  }
}

TEST(ReferencePinnedRod, TimeToAngleIsTheInverseOfAngleAt) {
  const bt::PinnedRod rod;
  for (double theta : {1e-6, 0.01, 0.1, 0.5, 1.0, 1.5}) {
    EXPECT_NEAR(rod.angle_at(rod.time_to_angle(theta)), theta, 1e-13 * std::max(1.0, theta));
  }
}

TEST(ReferencePinnedRod, SmallAngleLimitIsUniformAcceleration) {
  // Near the release cos(theta) ~ 1: theta ~ (k/2) t^2 / 2 with k/2 = m g (L/2) / J;
  // the next term is O(theta^3), so at t = 1e-3 s the relative difference is ~1e-11.
  const bt::PinnedRod rod;
  const double t = 1e-3;
  EXPECT_NEAR(rod.angle_at(t) / (rod.k() * t * t / 4.0), 1.0, 1e-9);
}

TEST(ReferencePinnedRod, ContactTimesOfThePaper) {
  const bt::PinnedRod rod;  // m = 1 kg, L = 1 m, D = 0.02184 m, g = 9.81
  const double ground = 0.173648;
  // On the rod axis at the tip: sin(theta) = 0.173648, i.e. 80 deg from the vertical.
  EXPECT_NEAR(rod.contact_angle(ground, false) * 180.0 / std::numbers::pi, 10.0, 1e-4);
  // The reference times are given to five decimals: +-5e-6 s.
  EXPECT_NEAR(rod.contact_time(ground, false), 0.15410, 5e-6);
  EXPECT_NEAR(rod.contact_time(ground, true), 0.14919, 5e-6);
  // The rim touches first: it sits D/2 cos(theta) lower than the axis point.
  EXPECT_LT(rod.contact_angle(ground, true), rod.contact_angle(ground, false));
}

TEST(ReferencePinnedRod, EnergyIsConserved) {
  const bt::PinnedRod rod;
  for (double theta : {0.0, 0.05, 0.17, 0.5}) {
    const double E = rod.kinetic_energy(rod.angular_velocity(theta)) + rod.potential_energy(theta);
    EXPECT_NEAR(E, 0.0, 1e-14);
  }
}

TEST(ReferencePinnedRod, RejectsAnglesOutsideTheQuarterSwing) {
  const bt::PinnedRod rod;
  EXPECT_THROW(rod.time_to_angle(-0.1), std::domain_error);
  EXPECT_THROW(rod.time_to_angle(2.0), std::domain_error);
}
