// The independent recursive Newton-Euler (tests/support/rigid_chain.h) that the IRB 1600
// torque test trusts, checked against a second formulation: Lagrange's equations with the
// kinetic and potential energy built from geometric Jacobians and differentiated
// numerically; and against closed forms for one link and the robot's known poses.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/support/irb1600_chain.h"
#include "tests/support/rigid_chain.h"

namespace bt = bondsim::testing;

namespace {

// A random but physically valid link: a box of random size and mass, rotated at random,
// so the inertia is positive definite and satisfies the triangle inequalities.
void randomise_links(bt::RevoluteChain& chain, std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(1.0, 60.0), side(0.05, 0.6), off(-0.3, 0.3);
  for (auto& L : chain.links) {
    L.mass = mass(rng);
    const double a = side(rng), b = side(rng), c = side(rng);
    const Eigen::Vector3d principal(L.mass * (b * b + c * c) / 12.0, L.mass * (a * a + c * c) / 12.0,
                                    L.mass * (a * a + b * b) / 12.0);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(Eigen::Vector4d::Random().normalized()).toRotationMatrix();
    L.inertia = R * principal.asDiagonal() * R.transpose();
    L.com = Eigen::Vector3d(off(rng), off(rng), off(rng));
  }
}

Eigen::VectorXd random_vector(std::mt19937& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// Lagrange: tau = d/dt (M qd) - dT/dq + dV/dq, with M qd analytic (T is quadratic in qd)
// and the rest by central differences in q:
//   d/dt (M qd) = M qdd + [M(q + h qd) - M(q - h qd)] / (2h) qd,
//   dT/dq_k = [T(q + h e_k, qd) - T(q - h e_k, qd)] / (2h), the same for V.
Eigen::VectorXd lagrange_torques(const bt::RevoluteChain& chain, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, double h) {
  const Eigen::MatrixXd M = bt::mass_matrix(chain, q);
  const Eigen::MatrixXd Mdot =
      (bt::mass_matrix(chain, q + h * qd) - bt::mass_matrix(chain, q - h * qd)) / (2.0 * h);
  Eigen::VectorXd tau = M * qdd + Mdot * qd;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(q.size());
    dq[k] = h;
    const double dT =
        (bt::kinetic_energy(chain, q + dq, qd) - bt::kinetic_energy(chain, q - dq, qd)) / (2.0 * h);
    const double dV =
        (bt::potential_energy(chain, q + dq) - bt::potential_energy(chain, q - dq)) / (2.0 * h);
    tau[k] += -dT + dV;
  }
  return tau;
}

}  // namespace

TEST(ReferenceRigidChain, SingleLinkMatchesPendulumClosedForm) {
  // One link about z, centre of mass at l along x, gravity along -y:
  //   tau = (Izz + m l^2) qdd + m g l cos q   (Izz about the centre of mass).
  bt::RevoluteChain chain;
  chain.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  bt::RevoluteLink L;
  L.mass = 2.5;
  L.com = Eigen::Vector3d(0.4, 0.0, 0.0);
  L.inertia = Eigen::Vector3d(0.01, 0.2, 0.3).asDiagonal();
  chain.links.push_back(L);
  for (double q : {-2.0, -0.3, 0.0, 0.7, 2.9}) {
    Eigen::VectorXd vq(1), vqd(1), vqdd(1);
    vq << q;
    vqd << 1.7;  // a centripetal term must not reach the torque about the axis
    vqdd << -3.1;
    const double expected = (0.3 + 2.5 * 0.16) * -3.1 + 2.5 * 9.81 * 0.4 * std::cos(q);
    // Both are a handful of floating-point operations on O(10) numbers.
    EXPECT_NEAR(bt::rne_torques(chain, vq, vqd, vqdd)[0], expected, 1e-12) << "q = " << q;
  }
}

TEST(ReferenceRigidChain, NewtonEulerAgreesWithLagrangeOnIrb1600Geometry) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 40; ++trial) {
    bt::RevoluteChain chain = bt::irb1600_chain();
    randomise_links(chain, rng);
    const Eigen::VectorXd q = random_vector(rng, 6, std::numbers::pi);
    const Eigen::VectorXd qd = random_vector(rng, 6, 2.0);
    const Eigen::VectorXd qdd = random_vector(rng, 6, 5.0);
    const Eigen::VectorXd rne = bt::rne_torques(chain, q, qd, qdd);
    const Eigen::VectorXd lag = lagrange_torques(chain, q, qd, qdd, 1e-5);
    // Central differences with h = 1e-5: truncation ~ h^2/6 |T'''| ~ 1e-10 of the energy
    // scale, rounding ~ eps |T| / h ~ 1e-11 of it; torques are O(10..1000) N m here, so
    // 1e-8 of the largest torque is a safe bound that still catches any wrong term
    // (a missing Coriolis or gyroscopic term is O(1) of it).
    const double scale = rne.lpNorm<Eigen::Infinity>();
    EXPECT_LT((rne - lag).lpNorm<Eigen::Infinity>(), 1e-8 * scale) << "trial " << trial;
  }
}

TEST(ReferenceRigidChain, NewtonEulerColumnsAreTheMassMatrix) {
  // With zero velocity and gravity, rne(q, 0, e_j) is column j of M(q): a second, exact
  // check of the inertial part against the Jacobian formula.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    bt::RevoluteChain chain = bt::irb1600_chain(0.0);
    randomise_links(chain, rng);
    const Eigen::VectorXd q = random_vector(rng, 6, std::numbers::pi);
    const Eigen::MatrixXd M = bt::mass_matrix(chain, q);
    for (Eigen::Index j = 0; j < 6; ++j) {
      const Eigen::VectorXd col =
          bt::rne_torques(chain, q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Unit(6, j));
      // Exact algebra both ways; entries O(1..100) kg m^2, rounding ~1e-14 of that.
      EXPECT_LT((col - M.col(j)).lpNorm<Eigen::Infinity>(), 1e-11 * M.lpNorm<Eigen::Infinity>());
    }
    EXPECT_LT((M - M.transpose()).lpNorm<Eigen::Infinity>(), 1e-12 * M.lpNorm<Eigen::Infinity>());
  }
}

TEST(ReferenceRigidChain, ForwardDynamicsInvertsInverseDynamics) {
  std::mt19937 rng(99);
  bt::RevoluteChain chain = bt::irb1600_chain();
  randomise_links(chain, rng);
  const Eigen::VectorXd q = random_vector(rng, 6, 3.0), qd = random_vector(rng, 6, 2.0);
  const Eigen::VectorXd qdd = random_vector(rng, 6, 5.0);
  const Eigen::VectorXd tau = bt::rne_torques(chain, q, qd, qdd);
  // M is well conditioned for these links (cond < 1e4), so 1e-9 absolute on O(5) rad/s^2.
  EXPECT_LT((bt::forward_dynamics(chain, q, qd, tau) - qdd).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(ReferenceRigidChain, Irb1600FlangeAtThePapersPoses) {
  const bt::RevoluteChain chain = bt::irb1600_chain();
  // Zero pose: 150 + 600 + 65 = 815 mm ahead, 486.5 + 475 = 961.5 mm up.
  const Eigen::Vector3d start = bt::irb1600_flange(chain, Eigen::VectorXd::Zero(6));
  EXPECT_NEAR((start - Eigen::Vector3d(0.815, 0.0, 0.9615)).norm(), 0.0, 1e-15);
  // End of the Eq. 3 motion (t = 25 s): the paper's (302.766, 0, 1298.061) mm, given to
  // three decimals of a millimetre, hence 5e-7 m.
  const Eigen::Vector3d end = bt::irb1600_flange(chain, bt::irb1600_eq3_q(25.0));
  EXPECT_NEAR(end.x(), 0.302766, 5e-7);
  EXPECT_NEAR(end.y(), 0.0, 1e-12);
  EXPECT_NEAR(end.z(), 1.298061, 5e-7);
}
