// Tables in whole runs: a mass driven along a cubic table of positions (index reduction
// through the spline) and a mass pushed by a measured force, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

namespace bondsim::test {
namespace {

double spline(double t, unsigned order) {  // natural spline through (0,0), (1,1), (2,0)
  const double s = t <= 1 ? t : 2 - t, sign = t <= 1 ? 1.0 : -1.0;
  if (order == 0) return 1.5 * s - 0.5 * s * s * s;
  if (order == 1) return sign * (1.5 - 1.5 * s * s);
  return -3 * s;
}

TEST(Tables, DriveAlongACubicTableOfPositions) {
  const EngineRun r = run_model("table_drive.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed);
  ASSERT_GT(r.rec.t.size(), 150u);
  // Index reduction makes x a state (its constraint differentiated twice); at rtol 1e-10
  // it drifts from the table by 2.8e-10 (measured).  The force, m S'', is within 8.4e-11
  // except at the node t = 1, where the spline's third derivative jumps and IDA's
  // interpolated derivative is off by 4.1e-6 (measured); 1e-9 and 1e-5.
  EXPECT_LT(max_error(r.rec, "x_m", [](double t) { return spline(t, 0); }), 1e-9);
  EXPECT_LT(max_error(r.rec, "v_mps", [](double t) { return spline(t, 1); }), 1e-9);
  const std::size_t f = r.rec.column("F_N");
  ASSERT_LT(f, r.rec.columns.size());
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double t = r.rec.t[i];
    EXPECT_NEAR(r.rec.rows[i][f], 2 * spline(t, 2), std::fabs(t - 1) < 1e-9 ? 1e-5 : 1e-9) << t;
  }
}

TEST(Tables, MassPushedByAMeasuredForce) {
  const EngineRun r = run_model("measured_force.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed);
  // IDA at rtol 1e-10 across the force's kink at t = 1: 3.7e-10 measured.
  const double err = max_error(r.rec, "v_mps", [](double t) { return (t <= 1 ? t * t : 4 * t - t * t - 2) / 2; });
  EXPECT_LT(err, 2e-9) << err;
}

}  // namespace
}  // namespace bondsim::test
