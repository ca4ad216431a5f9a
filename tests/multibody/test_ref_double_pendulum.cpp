// The hand-written Lagrange double pendulum (tests/support/double_pendulum.h) against the
// generic Newton-Euler chain (tests/support/rigid_chain.h) and against its own energy.

#include <gtest/gtest.h>

#include <random>

#include "tests/support/double_pendulum.h"
#include "tests/support/ode_rk4.h"
#include "tests/support/rigid_chain.h"

namespace bt = bondsim::testing;

namespace {
bt::RevoluteChain as_chain(const bt::DoublePendulum& p) {
  bt::RevoluteChain c;
  c.gravity = Eigen::Vector3d(0.0, -p.g, 0.0);
  bt::RevoluteLink a, b;
  a.parent = -1;
  a.mass = p.m1;
  a.com = Eigen::Vector3d(p.lc1, 0.0, 0.0);
  // Izz is what matters in the plane; the other moments must not change the motion.
  a.inertia = Eigen::Vector3d(0.3, 0.7, p.Izz1).asDiagonal();
  b.parent = 0;
  b.offset = Eigen::Vector3d(p.l1, 0.0, 0.0);
  b.mass = p.m2;
  b.com = Eigen::Vector3d(p.lc2, 0.0, 0.0);
  b.inertia = Eigen::Vector3d(0.2, 0.9, p.Izz2).asDiagonal();
  c.links = {a, b};
  return c;
}
}  // namespace

TEST(ReferenceDoublePendulum, LagrangeAgreesWithNewtonEuler) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.2, 2.0), ang(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    bt::DoublePendulum p;
    p.m1 = pos(rng);
    p.m2 = pos(rng);
    p.l1 = pos(rng);
    p.lc1 = 0.5 * pos(rng);
    p.lc2 = 0.5 * pos(rng);
    p.Izz1 = 0.1 * pos(rng);
    p.Izz2 = 0.1 * pos(rng);
    const Eigen::Vector2d q(ang(rng), ang(rng)), qd(ang(rng), ang(rng)), tau(ang(rng), ang(rng));
    const Eigen::Vector2d lagrange = p.acceleration(q, qd, tau);
    const Eigen::VectorXd ne = bt::forward_dynamics(as_chain(p), q, qd, tau);
    // Two exact formulations; M's condition number stays below ~1e3 for these ranges,
    // so 1e-10 on accelerations of O(10) rad/s^2 is rounding with a wide margin.
    EXPECT_LT((lagrange - Eigen::Vector2d(ne[0], ne[1])).lpNorm<Eigen::Infinity>(), 1e-10)
        << "trial " << trial;
  }
}

TEST(ReferenceDoublePendulum, EnergyIsConservedAndRichardsonErrorIsSmall) {
  const bt::DoublePendulum p;
  bt::OdeState y0(4);
  y0 << 0.0, 0.0, 0.0, 0.0;  // both links horizontal, at rest: a chaotic fall
  const double E0 = p.energy(y0.head<2>(), y0.tail<2>());
  const auto r = bt::rk4_richardson(p.rhs(), 0.0, y0, 3.0, 30000);
  // 1e-4 s steps: the measured error of the fine solution is tiny; 1e-9 rad leaves room
  // for the chaotic growth of the error over 3 s.
  EXPECT_LT(r.error, 1e-9);
  const double E1 = p.energy(r.value.head<2>(), r.value.tail<2>());
  EXPECT_NEAR(E1, E0, 1e-9);  // O(10) J energy scale
}
