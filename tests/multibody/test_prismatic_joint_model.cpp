// The prismatic joint (models/lib/multibody.bgm) on a turning rod: a bead sliding
// freely from rest on a rod turned at a constant rate (tests/multibody/models/
// bead_on_rotating_rod.bgm), against the exact r(t) = r0 cosh(w t) and the drive
// torque 2 m_b w r r' (the rod's own angular momentum is constant).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/multibody/multibody_run.h"

namespace bt = bondsim::testing;

TEST(PrismaticJointModel, BeadOnARotatingRodSlidesOutAsCoshAndLoadsTheDrive) {
  const bt::MultibodyRun run = bt::run_multibody_model("tests/multibody/models/bead_on_rotating_rod.bgm");
  ASSERT_EQ(run.outcome.end, bondsim::solve::RunEnd::Completed) << run.outcome.message;
  for (const auto& w : run.warnings) ADD_FAILURE() << "warning: " << w;
  const double w = 1.5, r0 = 0.4, mb = 0.5;
  double worst_r = 0.0, worst_s = 0.0, worst_tau = 0.0, peak_tau = 0.0;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const double t = run.t[k];
    const double r = r0 * std::cosh(w * t), rdot = r0 * w * std::sinh(w * t);
    worst_r = std::max(worst_r, std::fabs(run.at(k, "radius_m") - r));
    worst_s = std::max(worst_s, std::fabs(run.at(k, "s_m") - (r - r0)));
    const double tau = 2.0 * mb * w * r * rdot;
    worst_tau = std::max(worst_tau, std::fabs(run.at(k, "torque_Nm") - tau));
    peak_tau = std::max(peak_tau, std::fabs(tau));
  }
  std::printf("bead: max radius error %.3e m, slide %.3e m, drive torque %.3e N m (peak %.3f N m)\n", worst_r,
              worst_s, worst_tau, peak_tau);
  // r grows to ~4 m by t = 2 s; the integration at rtol 1e-10 keeps ~1e-9 relative.
  EXPECT_LE(worst_r, 1e-7);
  EXPECT_LE(worst_s, 1e-7);
  EXPECT_LE(worst_tau, 1e-6 * peak_tau);
}
