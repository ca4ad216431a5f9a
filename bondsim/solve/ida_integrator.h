#pragma once
// IDA on a CompiledDae: residual, analytic Jacobian (dense LU or KLU) and root
// functions as callbacks; (re)initialisation with consistent initial conditions
// (IDACalcIC for the algebraic unknowns and the derivatives); counters summed over
// restarts.  The event modes and the inputs belong to the run loop, which changes them
// only between calls (followed by a restart): every call that evaluates the model is
// given them, and the callbacks read them only during that call.

#include <string>
#include <vector>

#include "bondsim/dae/compiled.h"
#include "bondsim/solve/options.h"
#include "bondsim/solve/stats.h"
#include "bondsim/solve/step_polynomial.h"
#include "bondsim/solve/sundials_handles.h"

namespace bondsim::solve {

// What the equations read besides t, y and y': the inputs and the event modes, both
// constant over a call.
struct HeldSignals {
  const double* inputs = nullptr;
  const double* modes = nullptr;
};

class IdaIntegrator {
 public:
  IdaIntegrator(const dae::CompiledDae& model, const SolverOptions& options);
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  double* y();
  double* yp();

  // (Re)starts at t from y, yp (y's differential part is kept, the rest is computed).
  // tout1 is the next time the caller wants: it only sets the scale of IC's step.
  // Returns false with last_error() on failure.
  bool restart(double t, double tout1, const HeldSignals& held);

  // IDASolve(..., IDA_NORMAL): y, yp at tret (= tout, or a root before it).
  int advance(double tout, double& tret, const HeldSignals& held);
  // One internal step (IDA_ONE_STEP), never past the stop time; y, yp at tret (the
  // step's end, the stop time, or a root inside the step).
  int step(double tout, double& tret, const HeldSignals& held);
  void set_stop_time(double t);
  // The interpolating polynomial of the step just taken.
  void load_polynomial(StepPolynomial& p);
  std::vector<int> roots_found();

  void add_counters(RunStats& stats);  // counters since the last restart, then rebaseline
  // The size of the last step taken.
  double last_step() const;
  // Unknowns ordered by their share of the last step's local error estimate (weighted
  // as IDA's error test weighs them), the largest first, at most `count` of them.
  std::vector<std::size_t> largest_errors(std::size_t count);

  // The first residual entry that came out inf or NaN since clear_nonfinite(), and at
  // which time: IDA treats such an evaluation as recoverable (it retries with a smaller
  // step), so when it finally fails this says why.
  struct NonFinite {
    bool seen = false;
    std::size_t equation = 0;
    double t = 0.0, value = 0.0;
  };
  const NonFinite& nonfinite() const { return nonfinite_; }
  void clear_nonfinite() { nonfinite_ = {}; }
  const std::string& last_error() const { return last_error_; }
  const std::string& linear_solver() const { return linear_name_; }
  bool stop_requested() const;

  // The C callbacks (public for the SUNDIALS function pointers only).
  int residual(double t, const double* y, const double* yp, double* r);
  int jacobian(double t, double cj, const double* y, const double* yp, SUNMatrix J);
  int root_functions(double t, const double* y, const double* yp, double* g);
  void error(int code, const char* function, const char* message);
  int newton_converged(int iteration, double correction_norm, double tol);

 private:
  struct Counters {
    long steps = 0, res = 0, jac = 0, setups = 0, nni = 0, ncf = 0, etf = 0, ge = 0;
  };
  Counters read_counters() const;
  // The point the callbacks evaluate at: held_ is set for the duration of a call.
  dae::EvalPoint at(double t, const double* y, const double* yp) const {
    return {t, y, yp, held_.inputs, held_.modes};
  }
  class Holding;
  // Where the held modes give an inf or NaN, the modes the relations hold at that point
  // (into fallback_modes_); false if they are the held ones.
  bool modes_holding_at(double t, const double* y, const double* yp);

  const dae::CompiledDae& model_;
  const SolverOptions options_;
  HeldSignals held_;
  dae::TapeWorkspace residual_workspace_, jacobian_workspace_, root_workspace_, truth_workspace_;
  std::vector<double> fallback_modes_;
  ContextHandle ctx_;
  VectorHandle y_, yp_, id_, dky_;
  MatrixHandle A_;
  LinearSolverHandle ls_;
  NonlinearSolverHandle nls_;  // declared before mem_: IDA is freed first
  double first_correction_ = 0.0;
  NonFinite nonfinite_;
  IdaHandle mem_;
  bool sparse_ = false;
  bool initialised_ = false;
  Counters baseline_;
  std::string last_error_, linear_name_;
};

}  // namespace bondsim::solve
