#pragma once
// What a run cost and how well it kept its constraints (`bondsim run --stats`).

#include <string>

namespace bondsim::solve {

struct RunStats {
  // IDA's counters, summed over every restart (events, input changes).
  long steps = 0;
  long residual_evals = 0;
  long jacobian_evals = 0;
  long linear_setups = 0;       // iteration-matrix factorizations
  long nonlinear_iters = 0;     // Newton iterations
  long nonlinear_fails = 0;     // Newton convergence failures
  long error_test_fails = 0;
  long root_evals = 0;
  // The run loop's own counts.
  long events = 0;              // relation crossings found by root finding
  long event_exchanges = 0;     // exchanges at events (InputExchange::exchange_at_events)
  long when_fired = 0;          // `when` blocks whose actions ran
  long restarts = 0;            // re-initialisations after events and input changes
  long outputs = 0;
  // Index reduction's leftover constraints at the output times: the largest |residual|.
  double constraint_drift = 0.0;
  double drift_time = 0.0;
  std::string drift_constraint;
  // Steps after which the states were moved back onto the constraints, and how often
  // that needed a fresh pseudo-inverse (SolverOptions::project_steps).
  long projected_steps = 0;
  long projection_refreshes = 0;
  // Setup.
  std::string linear_solver;    // "dense" or "klu"
  std::size_t unknowns = 0, jacobian_nonzeros = 0, relations = 0, constraints = 0;
  double wall_seconds = 0.0;

  std::string format() const;   // several "name: value" lines
};

}  // namespace bondsim::solve
