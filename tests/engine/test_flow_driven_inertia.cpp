// tests/engine/models/flow_driven_inertia.bgm: the higher-index engine test model.  The
// flow source dictates the inertia's velocity; the model's p0 = 0 contradicts it and
// initialisation must move it (and warn); the source effort is e = m f' + c f.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(FlowDrivenInertia, MomentumIsDictatedAndTheEffortFollows) {
  const EngineRun r = run_model("flow_driven_inertia.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double A = 0.7, w = 3, m = 2, c = 0.5;
  // Measured at rtol 1e-10: 1.3e-9 m/s, 2.6e-9 N s, 1.0e-9 N; bounds two decades above.
  EXPECT_LT(max_error(r.rec, "v_mps", [&](double t) { return A * std::cos(w * t); }), 1e-7);
  EXPECT_LT(max_error(r.rec, "p_Ns", [&](double t) { return m * A * std::cos(w * t); }), 2e-7);
  EXPECT_LT(max_error(r.rec, "e_N",
                      [&](double t) { return -m * A * w * std::sin(w * t) + c * A * std::cos(w * t); }),
            1e-7);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("changed to 0.7"), std::string::npos) << r.warnings[0];
  // At the p0 argument that was overridden, not at the bond.
  EXPECT_NE(r.warnings[0].find("flow_driven_inertia.bgm:11:18: "), std::string::npos) << r.warnings[0];
  EXPECT_EQ(r.analysis.max_differentiations, 1u);
  // The differentiated constraint's lower form drifts by the global error: measured
  // 1.5e-9.  Bound: ~3x.
  EXPECT_LT(r.stats.constraint_drift, 5e-9);
}
