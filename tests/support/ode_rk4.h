#pragma once
// Fixed-step classical Runge-Kutta (RK4) with a Richardson error estimate: the
// independent integrator of the multibody reference solutions (pinned rod, double
// pendulum, free rigid body).  It shares nothing with the engine (no IDA, no BDF), so
// agreement between the two is evidence, not an echo.
//
// Why fixed-step RK4 and not an adaptive pair: with a fixed step the global error of
// the result is c*h^4 + O(h^5); integrating once with h and once with h/2 both gives a
// better value (Richardson: y_{h/2} + (y_{h/2} - y_h)/15) and a measured error bound
// |y_{h/2} - y_h|/15 that the tests can quote, instead of trusting a tolerance knob.

#include <cmath>
#include <cstddef>
#include <functional>
#include <stdexcept>

#include <Eigen/Dense>

namespace bondsim::testing {

using OdeState = Eigen::VectorXd;
// Right-hand side y' = f(t, y).
using OdeRhs = std::function<OdeState(double t, const OdeState& y)>;

// One classical RK4 step of size h from (t, y).
inline OdeState rk4_step(const OdeRhs& f, double t, const OdeState& y, double h) {
  const OdeState k1 = f(t, y);
  const OdeState k2 = f(t + 0.5 * h, y + (0.5 * h) * k1);
  const OdeState k3 = f(t + 0.5 * h, y + (0.5 * h) * k2);
  const OdeState k4 = f(t + h, y + h * k3);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Integrates from (t0, y0) to t1 in exactly `steps` equal steps.
inline OdeState rk4_integrate(const OdeRhs& f, double t0, const OdeState& y0, double t1,
                              std::size_t steps) {
  if (steps == 0) throw std::invalid_argument("rk4_integrate: steps must be positive");
  const double h = (t1 - t0) / static_cast<double>(steps);
  OdeState y = y0;
  for (std::size_t i = 0; i < steps; ++i) y = rk4_step(f, t0 + static_cast<double>(i) * h, y, h);
  return y;
}

struct RichardsonResult {
  OdeState value;  // extrapolated: y_{h/2} + (y_{h/2} - y_h) / 15
  double error;    // max-norm estimate of the error of y_{h/2}: |y_{h/2} - y_h|_inf / 15
};

// Integrates with `steps` and with 2*`steps` steps and extrapolates.
inline RichardsonResult rk4_richardson(const OdeRhs& f, double t0, const OdeState& y0, double t1,
                                       std::size_t steps) {
  const OdeState coarse = rk4_integrate(f, t0, y0, t1, steps);
  const OdeState fine = rk4_integrate(f, t0, y0, t1, 2 * steps);
  const OdeState diff = fine - coarse;
  return {fine + diff / 15.0, diff.lpNorm<Eigen::Infinity>() / 15.0};
}

// Samples a trajectory at t0 + k*dt (k = 0..n) with `substeps` RK4 steps per
// interval; calls sample(t, y) at each sample time.  Used to compare a reference
// against an engine's CSV rows at the same output times.
inline void rk4_sample(const OdeRhs& f, double t0, const OdeState& y0, double dt, std::size_t n,
                       std::size_t substeps,
                       const std::function<void(double, const OdeState&)>& sample) {
  if (substeps == 0) throw std::invalid_argument("rk4_sample: substeps must be positive");
  OdeState y = y0;
  sample(t0, y);
  const double h = dt / static_cast<double>(substeps);
  for (std::size_t k = 0; k < n; ++k) {
    const double ta = t0 + static_cast<double>(k) * dt;
    for (std::size_t i = 0; i < substeps; ++i) y = rk4_step(f, ta + static_cast<double>(i) * h, y, h);
    sample(t0 + static_cast<double>(k + 1) * dt, y);
  }
}

}  // namespace bondsim::testing
