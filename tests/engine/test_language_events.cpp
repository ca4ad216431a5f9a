// Event actions in whole runs: a ball with a coefficient of restitution (impact times
// and bounce heights in closed form) and a heater's relay with hysteresis (switching
// times in closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/engine/engine_run.h"

namespace bondsim::test {
namespace {

std::vector<double> became_true(const Recorder& rec, const std::string& relation_part) {
  std::vector<double> t;
  for (const auto& [time, what] : rec.events)
    if (what.find(relation_part) != std::string::npos && what.find("became true") != std::string::npos)
      t.push_back(time);
  return t;
}

TEST(WhenActions, BallWithACoefficientOfRestitution) {
  const EngineRun r = run_model("restitution_ball.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed);
  const double g = 9.81, e = 0.8, h0 = 1.0, v1 = std::sqrt(2 * g * h0);
  // Impact k (0-based) at t_k; after it the ball leaves at e^(k+1) v1.
  std::vector<double> impact{std::sqrt(2 * h0 / g)};
  while (impact.back() < 3.0) impact.push_back(impact.back() + 2 * std::pow(e, impact.size()) * v1 / g);
  impact.pop_back();
  const std::vector<double> found = became_true(r.rec, "height < 0");
  ASSERT_EQ(found.size(), impact.size());
  ASSERT_EQ(found.size(), 6u);
  EXPECT_EQ(r.stats.when_fired, 6);
  // Root finding at rtol 1e-10 on parabolas (the integration is exact up to rounding
  // for a constant force): 4.6e-14 measured over the six impacts; 1e-10.
  for (std::size_t k = 0; k < impact.size(); ++k) EXPECT_NEAR(found[k], impact[k], 1e-10) << k;
  // The height along the whole run against the piecewise parabola, and the apex of each
  // bounce: e^(2k) h0.  1.4e-13 measured; 1e-9.
  auto height = [&](double t) {
    if (t < impact[0]) return h0 - g * t * t / 2;
    std::size_t k = 0;
    while (k + 1 < impact.size() && t >= impact[k + 1]) ++k;
    const double s = t - impact[k], v = std::pow(e, k + 1) * v1;
    return v * s - g * s * s / 2;
  };
  EXPECT_LT(max_error(r.rec, "h_m", height), 1e-9);
  for (std::size_t k = 0; k + 1 < impact.size(); ++k) {
    double apex = 0.0;
    for (std::size_t i = 0; i < r.rec.t.size(); ++i)
      if (r.rec.t[i] > impact[k] && r.rec.t[i] < impact[k + 1]) apex = std::max(apex, r.rec.at(i, "h_m"));
    // Rows every 1 ms: the sampled apex is below the true one by at most g (0.5 ms)^2 / 2.
    EXPECT_NEAR(apex, std::pow(e, 2.0 * static_cast<double>(k + 1)) * h0, g * 0.0005 * 0.0005 / 2 + 1e-9) << k;
  }
}

TEST(WhenActions, RelayWithHysteresis) {
  const EngineRun r = run_model("relay_heater.bgm");
  ASSERT_EQ(r.rec.how, solve::RunEnd::Completed);
  const double tau = 50, hot = 20 + 100 * 0.5;
  const double first = tau * std::log((hot - 55) / (hot - 60));
  const double heat = tau * std::log((hot - 50) / (hot - 60)), cool = tau * std::log((60.0 - 20) / (50.0 - 20));
  const std::vector<double> off = became_true(r.rec, "> 60"), on = became_true(r.rec, "< 50");
  ASSERT_GE(off.size(), 9u);
  ASSERT_GE(on.size(), 9u);
  EXPECT_EQ(r.stats.when_fired, static_cast<long>(off.size() + on.size()));
  // The switching times' error grows by 3.1e-8 s a cycle (measured): the temperature's
  // integration error at rtol 1e-10, ~6e-9 K, over its slope of 0.2 to 0.8 K/s at the
  // thresholds, at each switch.  Bound: 5e-8 s per cycle.
  for (std::size_t k = 0; k < off.size(); ++k)
    EXPECT_NEAR(off[k], first + static_cast<double>(k) * (heat + cool), 5e-8 * static_cast<double>(k + 1)) << k;
  for (std::size_t k = 0; k < on.size(); ++k)
    EXPECT_NEAR(on[k], first + cool + static_cast<double>(k) * (heat + cool), 5e-8 * static_cast<double>(k + 1)) << k;
  // The relay's state, a discrete variable, is an output: off between each off-switch
  // and the next on-switch.
  for (std::size_t i = 0; i < r.rec.t.size(); ++i) {
    const double t = r.rec.t[i];
    const double phase = std::fmod(t - first, heat + cool);
    if (t > first + 1e-6 && phase > 1e-6 && phase < cool - 1e-6) {
      EXPECT_EQ(r.rec.at(i, "on"), 0.0) << t;
    }
    if (t < first - 1e-6 || (phase > cool + 1e-6 && phase < heat + cool - 1e-6)) {
      EXPECT_EQ(r.rec.at(i, "on"), 1.0) << t;
    }
  }
}

std::string load_error(const std::string& text) {
  try {
    const graph::LoadedModel lm = graph::load_model_text(text, "w.bgm", {});
    const dae::CompiledDae model(dae::analyse(lm.system));
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(WhenActions, ErrorsNameTheirPlace) {
  const std::string base = "model m {\n  state x = 1;\n  variable y;\n  equation der(x) = -x;\n  equation y = 2 * x;\n";
  EXPECT_EQ(load_error(base + "  when x < 0.5 { y = 1; }\n}\n"),
            "w.bgm:6:18: error: found 'y' assigned in 'when', expected a discrete variable of the model (declared "
            "'discrete y = START;')");
  EXPECT_EQ(load_error(base + "  when x < 0.5 { reinit(y, 1); }\n}\n").substr(0, 56),
            "w.bgm:6:18: error: found reinit of y, which is not a sta");
  EXPECT_EQ(load_error(base + "  when x < 0.5 { reinit(2 * x, 1); }\n}\n").substr(0, 78),
            "w.bgm:6:25: error: found an expression that is not an unknown as the target of");
  EXPECT_EQ(load_error(base + "  discrete d = 0;\n  when d + 1 { d = 1; }\n}\n").substr(0, 70),
            "w.bgm:7:8: error: found a condition without a relation of the unknowns");
  EXPECT_EQ(load_error(base + "  discrete d = 0;\n  state z = d;\n  equation der(z) = 0;\n}\n").substr(0, 44),
            "w.bgm:7:13: error: found discrete variable d");
  EXPECT_EQ(load_error(base + "  discrete d = 0;\n  when x < 0.5 { d = [1, 2]; }\n}\n").substr(0, 53),
            "w.bgm:7:22: error: found a 2-vector as the new value,");
}

}  // namespace
}  // namespace bondsim::test
