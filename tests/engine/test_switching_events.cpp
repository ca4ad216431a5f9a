// Relations decided at the start from the direction of motion, and abs/sign/min/max as
// events: the models in tests/engine/models against their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

namespace {
// The event times of a run whose text contains `what`.
std::vector<double> events_with(const EngineRun& r, const std::string& what) {
  std::vector<double> t;
  for (const auto& [time, text] : r.rec.events)
    if (text.find(what) != std::string::npos) t.push_back(time);
  return t;
}
}  // namespace

TEST(StartOnBoundary, BallAtGroundLevelMovingDownBounces) {
  const EngineRun r = run_model("ball_at_ground.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  // In contact from t = 0 with v(0) = -v0: x(s) = -(mg/k)(1 - cos ws) - (v0/w) sin ws,
  // back at x = 0 after s = (2 pi - 2 phi)/w, phi = atan2(v0/w, mg/k), moving up at v0;
  // it lands again 2 v0/g later, at v0, and leaves after the same contact time.
  const double m = 1, g = 9.81, k = 1e4, v0 = 2, w = std::sqrt(k / m);
  const double phi = std::atan2(v0 / w, m * g / k);
  const double t1 = (2 * std::numbers::pi - 2 * phi) / w, t2 = t1 + 2 * v0 / g, t3 = t2 + t1;
  ASSERT_EQ(r.rec.events.size(), 3u);
  // As in BouncingMass: root finding to ~1e-14 s, the crossing moves with the
  // integration error (rtol 1e-10); measured < 1e-9 s.
  EXPECT_NEAR(r.rec.events[0].first, t1, 1e-8);
  EXPECT_NE(r.rec.events[0].second.find("(height.q < 0) became false"), std::string::npos)
      << r.rec.events[0].second;
  EXPECT_NEAR(r.rec.events[1].first, t2, 1e-8);
  EXPECT_NEAR(r.rec.events[2].first, t3, 1e-8);
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double s = r.rec.t[i];
    if (s > t1) break;
    const double x = -(m * g / k) * (1 - std::cos(w * s)) - (v0 / w) * std::sin(w * s);
    // Measured 2e-11 m; the bound leaves a decade.
    EXPECT_NEAR(r.rec.at(i, "x_m"), x, 3e-10) << "t=" << s;
  }
}

TEST(StartOnBoundary, RectifierConductsFromTheFirstHalfWave) {
  const EngineRun r = run_model("half_wave_rectifier.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  // While the diode conducts: C v' = (V sin wt - v)/Ron - v/RL, v(0) = 0, so
  // v = A sin wt + B cos wt - B exp(-a t), a = (1/Ron + 1/RL)/C, b = V/(Ron C),
  // A = a b/(a^2 + w^2), B = -w b/(a^2 + w^2).  Compared while the closed form has
  // the diode forward-biased.
  const double V = 10, w = 2 * std::numbers::pi * 50, Ron = 1, C = 1e-3, RL = 100;
  const double a = (1 / Ron + 1 / RL) / C, b = V / (Ron * C);
  const double A = a * b / (a * a + w * w), B = -w * b / (a * a + w * w);
  std::size_t compared = 0;
  for (std::size_t i = 1; i < r.rec.t.size(); ++i) {
    const double t = r.rec.t[i];
    const double v = A * std::sin(w * t) + B * std::cos(w * t) - B * std::exp(-a * t);
    if (V * std::sin(w * t) - v <= 0) break;
    // The state is the charge (~1e-4 C) with atol 1e-12 C, i.e. 1e-9 V of v = q/C per
    // step: measured 3.9e-9 V (at t = 1 ms, in the initial transient).  Bound ~2.5x.
    EXPECT_NEAR(r.rec.at(i, "vC_V"), v, 1e-8) << "t=" << t;
    ++compared;
  }
  EXPECT_GT(compared, 400u);  // the conducting part of the first half-wave (~5 ms of 10 us rows)
}

TEST(SwitchingFunctions, SignInCoulombFrictionSwitchesAtTheReversal) {
  const EngineRun r = run_model("coulomb_slide.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  // v = v0 - (F + Ff) t/m until t1 = m v0/(F + Ff), then v = -(F - Ff)(t - t1)/m.
  const double m = 2, F = 3, Ff = 1, v0 = 4, t1 = m * v0 / (F + Ff), x1 = v0 * t1 / 2;
  const auto falls = events_with(r, "(mass.f > 0) became false");
  const auto rises = events_with(r, "(mass.f < 0) became true");
  ASSERT_EQ(falls.size(), 1u);
  ASSERT_EQ(rises.size(), 1u);
  // Located to the root finder's tolerance; measured < 1e-12 s.
  EXPECT_NEAR(falls[0], t1, 1e-9);
  EXPECT_NEAR(rises[0], t1, 1e-9);
  EXPECT_EQ(r.rec.events.size(), 2u);
  const double worst = max_error(r.rec, "x_m", [&](double t) {
    if (t <= t1) return v0 * t - 0.5 * (F + Ff) / m * t * t;
    const double s = t - t1;
    return x1 - 0.5 * (F - Ff) / m * s * s;
  });
  // Piecewise quadratic: exact for BDF up to its tolerance; measured 4e-11 m.
  EXPECT_LT(worst, 1e-9);
}

TEST(SwitchingFunctions, CoulombFrictionBringsAMassToRestInBoundedSteps) {
  const EngineRun r = run_model("coulomb_stop.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double m = 2, Ff = 1, v0 = 4, t1 = m * v0 / Ff, x1 = m * v0 * v0 / (2 * Ff);
  const auto stop = events_with(r, "(mass.f > 0) became false");
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_NEAR(stop[0], t1, 1e-9);
  const double worst = max_error(r.rec, "x_m", [&](double t) {
    return t <= t1 ? v0 * t - 0.5 * Ff / m * t * t : x1;
  });
  EXPECT_LT(worst, 1e-9);
  // Without the event IDA took ~1e6 steps per second of wall time from t1 on and
  // never reached the end; with it the rest is one mode.
  EXPECT_LT(r.stats.steps, 2000);
}

TEST(SwitchingFunctions, AFastStopSettlesWhateverTheScaleOfTheVelocity) {
  const EngineRun r = run_model("coulomb_stop_fast.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double m = 2, Ff = 1e5, v0 = 4e5, t1 = m * v0 / Ff, x1 = m * v0 * v0 / (2 * Ff);
  ASSERT_EQ(r.rec.events.size(), 1u);
  EXPECT_NEAR(r.rec.events[0].first, t1, 1e-9);
  // x reaches 1.6e6 m; measured 7e-10 m, the bound ~14x that.
  const double worst = max_error(r.rec, "x_m", [&](double t) {
    return t <= t1 ? v0 * t - 0.5 * Ff / m * t * t : x1;
  });
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(r.stats.steps, 2000);
}
