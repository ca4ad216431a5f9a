// tests/engine/models/junction_network.bgm: a series RL branch feeding a parallel RC
// node.  L i' = E - R1 i - vC, C vC' = i - vC / R2, from rest: the exact solution is
// x(t) = x_inf + exp(A t)(x0 - x_inf), with the 2x2 exponential in closed form; the
// steady state is i = E / (R1 + R2), vC = E R2 / (R1 + R2).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/engine_run.h"

using namespace bondsim::test;

TEST(JunctionNetwork, TransientAndSteadyStateMatchTheCircuit) {
  const EngineRun r = run_model("junction_network.bgm");
  ASSERT_EQ(r.outcome.end, bondsim::solve::RunEnd::Completed) << r.outcome.message;
  const double E = 12, R1 = 2, R2 = 4, L = 0.05, C = 0.01;
  const double A11 = -R1 / L, A12 = -1 / L, A21 = 1 / C, A22 = -1 / (R2 * C);
  const double i_inf = E / (R1 + R2), v_inf = E * R2 / (R1 + R2);
  // Complex eigenvalues alpha +- i beta: exp(At) = e^(alpha t)[cos(bt) I + sin(bt)/b (A - alpha I)].
  const double alpha = 0.5 * (A11 + A22);
  const double beta = std::sqrt((A11 * A22 - A12 * A21) - alpha * alpha);
  auto state = [&](double t, double& i, double& v) {
    const double e = std::exp(alpha * t), cs = std::cos(beta * t), sn = std::sin(beta * t) / beta;
    const double d0 = -i_inf, d1 = -v_inf;  // x0 - x_inf (the circuit starts at rest)
    i = i_inf + e * (cs * d0 + sn * ((A11 - alpha) * d0 + A12 * d1));
    v = v_inf + e * (cs * d1 + sn * (A21 * d0 + (A22 - alpha) * d1));
  };
  auto i_exact = [&](double t) { double i, v; state(t, i, v); return i; };
  auto v_exact = [&](double t) { double i, v; state(t, i, v); return v; };
  // rtol 1e-10: measured 4.6e-9 A on 2 A and 1.4e-8 V on 8 V (~2e-9 relative).
  EXPECT_LT(max_error(r.rec, "i_A", i_exact), 5e-8);
  EXPECT_LT(max_error(r.rec, "vC_V", v_exact), 1e-7);
  // After 3 s the transient (decay rate 32.5 /s) is e^-97 of its start: steady state.
  const std::size_t last = r.rec.t.size() - 1;
  EXPECT_NEAR(r.rec.at(last, "i_A"), i_inf, 1e-9);
  EXPECT_NEAR(r.rec.at(last, "vC_V"), v_inf, 1e-9);
  EXPECT_NEAR(r.rec.at(last, "i_R2_A"), v_inf / R2, 1e-9);
  EXPECT_NEAR(r.rec.at(last, "P_battery_W"), E * i_inf, 1e-8);
  EXPECT_NEAR(r.rec.at(last, "P_loss_W"), E * i_inf, 1e-8);
}
