// tests/engine/models/bouncing_mass.bgm: contact onset and separation found by root
// finding on the if() relation, against the analytic times of free fall and of the
// undamped contact oscillation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(BouncingMass, ContactTimesMatchTheAnalyticOnes) {
  const EngineRun r = run_model("bouncing_mass.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double m = 1, g = 9.81, k = 1e4, h = 1;
  // Fall: contact at t1 = sqrt(2h/g) with v0 = g t1.  Contact: x(s) = (mg/k)(cos ws - 1)
  // - (v0/w) sin ws returns to 0 after s = (2 pi - 2 phi)/w, phi = atan2(v0/w, mg/k);
  // the mass leaves at v0 and lands again 2 v0/g later.
  const double t1 = std::sqrt(2 * h / g), v0 = g * t1, w = std::sqrt(k / m);
  const double phi = std::atan2(v0 / w, m * g / k);
  const double t2 = t1 + (2 * std::numbers::pi - 2 * phi) / w, t3 = t2 + 2 * v0 / g;
  const double t4 = t3 + (2 * std::numbers::pi - 2 * phi) / w;
  ASSERT_EQ(r.rec.events.size(), 4u);
  // Root finding locates each crossing of x = 0 to ~1e-14 s; the crossing itself moves
  // with the integration error of x (rtol 1e-10: ~1e-10 m at 4.4 m/s); measured
  // < 1e-9 s.  1e-8 s leaves a decade of margin.
  EXPECT_NEAR(r.rec.events[0].first, t1, 1e-8);
  EXPECT_NEAR(r.rec.events[1].first, t2, 1e-8);
  EXPECT_NEAR(r.rec.events[2].first, t3, 1e-8);
  EXPECT_NEAR(r.rec.events[3].first, t4, 1e-8);
  EXPECT_NE(r.rec.events[0].second.find("became true"), std::string::npos);
  // The event names the relation where the model wrote it (the ground's C element).
  EXPECT_NE(r.rec.events[0].second.find("bouncing_mass.bgm:12:3: (height.q < 0)"), std::string::npos)
      << r.rec.events[0].second;
  EXPECT_NE(r.rec.events[1].second.find("became false"), std::string::npos);
  // Energy m g x + m v^2 / 2 (+ k x^2 / 2 in contact) is conserved: no damping.
  double worst = 0;
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double x = r.rec.at(i, "x_m"), v = r.rec.at(i, "v_mps");
    const double E = m * g * x + 0.5 * m * v * v + (x < 0 ? 0.5 * k * x * x : 0.0);
    worst = std::max(worst, std::fabs(E - m * g * h));
  }
  // 9.81 J at rtol 1e-10, over two contacts: measured 8.0e-8 J.  Bound: ~4x.
  EXPECT_LT(worst, 3e-7);
  // Free fall between the contacts is exact up to the integration error carried
  // through the contact: measured 8.2e-9 m.  Bound: ~4x.
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double t = r.rec.t[i];
    if (t > t2 + 1e-3 && t < t3 - 1e-3) {
      const double s = t - t2;
      EXPECT_NEAR(r.rec.at(i, "x_m"), v0 * s - 0.5 * g * s * s, 3e-8) << "t=" << t;
    }
  }
}
