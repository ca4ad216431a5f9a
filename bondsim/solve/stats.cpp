#include "bondsim/solve/stats.h"

#include <cstdio>

namespace bondsim::solve {

std::string RunStats::format() const {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "unknowns: %zu (Jacobian nonzeros %zu, linear solver %s)\n"
                "steps: %ld\n"
                "residual evaluations: %ld\n"
                "Jacobian evaluations: %ld\n"
                "matrix factorizations: %ld\n"
                "nonlinear iterations: %ld (convergence failures %ld)\n"
                "error test failures: %ld\n"
                "root function evaluations: %ld (relations %zu)\n"
                "events: %ld, restarts: %ld\n"
                "output rows: %ld\n",
                unknowns, jacobian_nonzeros, linear_solver.c_str(), steps, residual_evals,
                jacobian_evals, linear_setups, nonlinear_iters, nonlinear_fails,
                error_test_fails, root_evals, relations, events, restarts, outputs);
  std::string s = buf;
  if (event_exchanges > 0) {
    std::snprintf(buf, sizeof buf, "exchanges at events: %ld\n", event_exchanges);
    s += buf;
  }
  if (when_fired > 0) {
    std::snprintf(buf, sizeof buf, "when actions: %ld\n", when_fired);
    s += buf;
  }
  if (constraints > 0) {
    std::snprintf(buf, sizeof buf, "constraint drift: max |residual| %.3g at t = %.6g s (%s)\n",
                  constraint_drift, drift_time, drift_constraint.c_str());
    s += buf;
    std::snprintf(buf, sizeof buf, "projection after steps: %ld (pseudo-inverse refreshed %ld times)\n",
                  projected_steps, projection_refreshes);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "wall time: %.4f s\n", wall_seconds);
  return s + buf;
}

}  // namespace bondsim::solve
