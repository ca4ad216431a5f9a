// models/impact_pendulum.bgm at its own defaults (1 s, 1 ms) against the exact pinned
// rod (tests/support/pinned_rod.h): the fall before the impact, the first contact time,
// energy conservation and dissipation, the contact's penetration bound, the rebound and
// the friction along the ground.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/multibody/multibody_run.h"
#include "tests/support/pinned_rod.h"

namespace bt = bondsim::testing;

namespace {

constexpr double kGround = 0.173648;  // m, the ground plane x = 173.648 mm
constexpr double kStiffness = 1e6;    // N/m, the model's k_contact
constexpr double kMu = 0.3;           // the model's mu

const bt::MultibodyRun& pendulum_run() {
  static const bt::MultibodyRun run = bt::run_multibody_model("models/impact_pendulum.bgm");
  return run;
}

// The contact force acts while both relations of PlaneContact hold (depth > 0 and the
// spring-damper push > 0); onset is the later of the first two crossings to true.
double first_contact(const bt::MultibodyRun& run) {
  int seen = 0;
  double onset = -1.0;
  for (const auto& [t, what] : run.events) {
    if (what.find("became true") == std::string::npos) continue;
    onset = t;
    if (++seen == 2) break;
  }
  return seen == 2 ? onset : -1.0;
}

double first_separation(const bt::MultibodyRun& run) {
  for (const auto& [t, what] : run.events)
    if (what.find("became false") != std::string::npos) return t;
  return -1.0;
}

}  // namespace

TEST(ImpactPendulumModel, RunsTheSecondWithItsDefaults) {
  const auto& run = pendulum_run();
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  EXPECT_DOUBLE_EQ(run.t.back(), 1.0);
  EXPECT_EQ(run.t.size(), 1001u);
  for (const auto& w : run.warnings) ADD_FAILURE() << "warning: " << w;
  ASSERT_EQ(run.bodies.size(), 1u);
  EXPECT_EQ(run.bodies[0].mass_kg, 1.0);
}

TEST(ImpactPendulumModel, FallsLikeTheExactPinnedRodUntilTheImpact) {
  const auto& run = pendulum_run();
  const bt::PinnedRod rod;  // m = 1 kg, L = 1 m, D = 0.02184 m, g = 9.81
  const double onset = first_contact(run);
  ASSERT_GT(onset, 0.0);
  double worst = 0.0, worst_tip = 0.0;
  std::size_t compared = 0;
  for (std::size_t k = 0; k < run.t.size() && run.t[k] < onset; ++k) {
    const double theta = rod.angle_at(run.t[k]);  // below the horizontal
    // phi is the joint angle about +z: the rod falls towards +x, a negative rotation.
    worst = std::max(worst, std::fabs(run.at(k, "phi_rad") + theta));
    worst_tip = std::max(worst_tip, std::fabs(run.at(k, "tip_x_mm") - 1000.0 * rod.L * std::sin(theta)));
    ++compared;
  }
  std::printf("pendulum: %zu samples before the impact, max angle error %.3e rad, tip x %.3e mm\n", compared, worst,
              worst_tip);
  EXPECT_GT(compared, 150u);
  EXPECT_LE(worst, 1e-6);     // the required bound (README)
  EXPECT_LE(worst_tip, 1e-3); // 1e-6 rad on a 1 m rod
}

TEST(ImpactPendulumModel, FirstContactAtTheAnalyticTime) {
  const auto& run = pendulum_run();
  const bt::PinnedRod rod;
  const double expected = rod.contact_time(kGround, /*rim=*/false);  // 0.15410 s, 80 deg from vertical
  const double onset = first_contact(run);
  std::printf("pendulum: first contact %.9f s, analytic %.9f s (tip on the rod axis)\n", onset, expected);
  // The crossing carries the state's integration error (~1e-9 m of tip position at
  // 2.2 m/s, ~1e-9 s) and the root finder's (~1e-14 s); 1e-7 s is a wide margin that
  // still separates it from the rim's 0.14919 s by a factor 5e4.
  EXPECT_NEAR(onset, expected, 1e-7);
  EXPECT_NEAR(std::asin(kGround / rod.L) * 180.0 / std::numbers::pi, 10.0, 1e-4);  // 80 deg from the vertical
}

TEST(ImpactPendulumModel, EnergyConstantBeforeTheImpactAndNeverGrowingAfter) {
  const auto& run = pendulum_run();
  const double onset = first_contact(run);
  ASSERT_GT(onset, 0.0);
  const double E0 = run.at(0, "energy_J");
  double drift = 0.0, growth = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    if (run.t[k] < onset) drift = std::max(drift, std::fabs(run.at(k, "energy_J") - E0));
    if (k > 0 && run.t[k - 1] >= onset)
      growth = std::max(growth, run.at(k, "energy_J") - run.at(k - 1, "energy_J"));
  }
  const double E_end = run.at(run.t.size() - 1, "energy_J");
  std::printf("pendulum: energy drift before impact %.3e J, largest growth after %.3e J, energy at 1 s %.6f J\n",
              drift, growth, E_end);
  EXPECT_LE(drift, 1e-8);  // the required bound (README)
  // After the impact the total (kinetic + gravity + contact spring) can only fall:
  // damping and friction take energy out.  Growth is allowed only at the integration's
  // own accuracy, the 1e-8 J it keeps before the impact.
  EXPECT_LE(growth, 1e-8);
  // And it does fall: the impacts dissipate a good part of the 0.85 J released by the fall.
  EXPECT_LT(E_end, E0 - 0.1);
}

TEST(ImpactPendulumModel, PenetrationWithinTheComplianceBound) {
  const auto& run = pendulum_run();
  const bt::PinnedRod rod;
  // docs/multibody.md: k d^2/2 <= (kinetic energy at onset) + (work of gravity during
  // the contact) <= T + m g d, since the rod's centre of mass sinks less than the tip.
  const double theta_c = rod.contact_angle(kGround, false);
  const double T = rod.kinetic_energy(rod.angular_velocity(theta_c));
  const double mg = rod.m * rod.g;
  const double bound = (mg + std::sqrt(mg * mg + 2.0 * kStiffness * T)) / kStiffness;
  double deepest = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) deepest = std::max(deepest, run.at(k, "penetration_mm") * 1e-3);
  std::printf("pendulum: deepest penetration %.4f mm, bound %.4f mm\n", deepest * 1e3, bound * 1e3);
  EXPECT_GT(deepest, 0.0);
  EXPECT_LE(deepest, bound);
}

TEST(ImpactPendulumModel, TheTipRebounds) {
  const auto& run = pendulum_run();
  const double separation = first_separation(run);
  ASSERT_GT(separation, first_contact(run));
  double highest = 1e300;  // smallest x (x points down) after the first separation
  for (std::size_t k = 0; k < run.t.size(); ++k)
    if (run.t[k] > separation) highest = std::min(highest, run.at(k, "tip_x_mm"));
  std::printf("pendulum: after the first impact the tip rises to x = %.3f mm (ground %.3f mm)\n", highest,
              kGround * 1e3);
  EXPECT_LT(highest, kGround * 1e3 - 50.0);  // a clear bounce, not a numerical wobble
}

TEST(ImpactPendulumModel, FrictionActsAlongTheGroundAgainstTheSlip) {
  const auto& run = pendulum_run();
  std::size_t in_contact = 0;
  double largest = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double fn = run.at(k, "normal_force_N"), ft = run.at(k, "friction_y_N"), slip = run.at(k, "slip_y_mps");
    if (fn <= 0.0) {
      EXPECT_EQ(ft, 0.0) << "friction without contact at t = " << run.t[k];
      continue;
    }
    ++in_contact;
    largest = std::max(largest, std::fabs(ft));
    // Coulomb: opposite to the slip, never above mu fn (1e-12 for rounding).
    if (slip != 0.0) {
      EXPECT_LT(ft * slip, 0.0) << "t = " << run.t[k];
    }
    EXPECT_LE(std::fabs(ft), kMu * fn * (1.0 + 1e-12)) << "t = " << run.t[k];
  }
  std::printf("pendulum: %zu samples in contact, largest friction %.3f N\n", in_contact, largest);
  EXPECT_GT(in_contact, 3u);
  EXPECT_GT(largest, 1.0);  // it really acts: the impact forces are hundreds of newtons
}

TEST(ImpactPendulumModel, OrientationStaysOrthonormal) {
  const auto& run = pendulum_run();
  EXPECT_EQ(run.rotating_bodies, 1u);
  std::printf("pendulum: orientation drift max |R^T R - I| = %.3e over 1 s\n", run.orthonormality_drift);
  // The drift covers the rod at every output row, each one finite.
  EXPECT_EQ(run.rotations_measured, run.t.size());
  // Measured 1.46e-9 over the impacts, ~3x below the bound; the angle bound above
  // (1e-6 rad) needs only ~1e-6.
  EXPECT_LE(run.orthonormality_drift, 5e-9);
}

TEST(ImpactPendulumModel, RimContactComesFirstAtItsAnalyticTime) {
  // contact_offset = D/2 moves the contact point to the rim of the tip's end face.
  const bt::PinnedRod rod;
  bondsim::graph::LoadOptions options;
  options.parameter_overrides["contact_offset"] = rod.D / 2.0;
  const bt::MultibodyRun run = bt::run_multibody_model("models/impact_pendulum.bgm", options, 0.16);
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  const double expected = rod.contact_time(kGround, /*rim=*/true);  // 0.14919 s
  std::printf("pendulum (rim): first contact %.9f s, analytic %.9f s\n", first_contact(run), expected);
  EXPECT_NEAR(first_contact(run), expected, 1e-7);  // as for the axis point
}
