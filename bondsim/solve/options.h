#pragma once
// Settings of one integration run.  The model's run defaults fill them first, the
// command line overrides (cli/cmd_run.cpp); see docs/solver.md for what each does.

#include <atomic>
#include <cstddef>
#include <optional>

namespace bondsim::solve {

enum class LinearSolverKind { Automatic, Dense, Sparse };

struct SolverOptions {
  double t_start = 0.0;
  double t_end = 1.0;
  double output_interval = 0.01;
  double rtol = 1e-6;
  double atol = 1e-8;
  std::optional<double> max_step;
  LinearSolverKind linear_solver = LinearSolverKind::Automatic;
  // Automatic: KLU from this many unknowns on, dense LU below (bench/engine measures
  // where the two cross on this machine; docs/solver.md gives the numbers).
  std::size_t sparse_threshold = 16;
  // Leave algebraic unknowns out of IDA's local error test.  They are determined by the
  // differential ones through index-1 equations, so their error follows the states'.
  bool suppress_algebraic = true;
  // Newton convergence test: estimate the convergence rate within each step (true) or
  // carry it over from earlier steps as IDA's default test does (false).  See
  // ida_integrator.cpp, IdaIntegrator::newton_converged.
  bool fresh_newton_rate = true;
  // KLU: pivot afresh at every factorisation (klu_pivoting.h) instead of refactoring
  // with the pivots of the first one after each restart.  Off by default: on the models
  // measured the refactorisation's solves are as accurate (docs/solver.md).
  bool klu_pivot_every_setup = false;
  // Stop IDA at every output time, so each row is a converged step that satisfies the
  // equations to the Newton tolerance.  Off by default: rows between steps are then read
  // from the step's interpolating polynomial, whose derivative (what eliminated
  // algebraic unknowns such as m·der(v) are computed from) is one order less accurate
  // than its value.  On costs at least one step per row.
  bool stop_at_outputs = false;
  // After every accepted step, move the states back onto the constraints index
  // reduction left and the model's invariants (step_projection.h): their drift then
  // stays at the step's local error instead of growing with time.  Off by default: the
  // corrections move the states by up to atol at step ends, and the algebraic efforts of
  // a kinematic drive read from der(v) then erred by 2.7e-6-8.5e-6 of their peak against
  // Pinocchio's RNEA (3.6e-8 without; tests/urdf).  `--projection on`.
  bool project_steps = false;
  int max_event_iterations = 20;
  long max_steps_per_output = 200000;
  // Budget of accepted IDA steps for the whole run (0: none).  In one-step mode IDA's
  // own per-call limit never triggers, so without a budget a run whose steps collapse
  // (a singularity, chattering) would go on until a signal stops it.
  long max_steps = 10000000;
  // A step this small relative to max(|t|, t_end - t_start), sustained for
  // stagnation_steps steps in a row, ends the run as stagnating.
  double stagnation_step = 1e-12;
  int stagnation_steps = 500;
  // Polled during the run (every residual evaluation): non-zero stops it cleanly.
  const std::atomic<int>* stop_request = nullptr;
};

}  // namespace bondsim::solve
