#include "bondsim/solve/ida_integrator.h"
#include "bondsim/solve/klu_pivoting.h"
#include "bondsim/solve/serial_kernels.h"

#include <ida/ida_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace bondsim::solve {

namespace {

IdaIntegrator& self(void* user_data) { return *static_cast<IdaIntegrator*>(user_data); }

int residual_cb(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* ud) {
  return self(ud).residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                           N_VGetArrayPointer(r));
}

int jacobian_cb(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector /*r*/,
                SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  return self(ud).jacobian(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), J);
}

int root_cb(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* ud) {
  return self(ud).root_functions(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
}

void error_cb(int code, const char* /*module*/, const char* function, char* msg, void* ud) {
  self(ud).error(code, function, msg);
}

int newton_test_cb(SUNNonlinearSolver nls, N_Vector /*ycor*/, N_Vector del, sunrealtype tol,
                   N_Vector ewt, void* ud) {
  int m = 0;
  if (SUNNonlinSolGetCurIter(nls, &m) != SUN_NLS_SUCCESS) return -1;
  return self(ud).newton_converged(m, N_VWrmsNorm(del, ewt), tol);
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("IDA setup failed: ") + what);
}

}  // namespace

// Gives the callbacks the held signals for one call, and takes them away after it.
class IdaIntegrator::Holding {
 public:
  Holding(IdaIntegrator& ida, const HeldSignals& held) : ida_(ida) { ida_.held_ = held; }
  ~Holding() { ida_.held_ = {}; }
  Holding(const Holding&) = delete;
  Holding& operator=(const Holding&) = delete;

 private:
  IdaIntegrator& ida_;
};

IdaIntegrator::IdaIntegrator(const dae::CompiledDae& model, const SolverOptions& options)
    : model_(model),
      options_(options),
      residual_workspace_(model.residual()),
      jacobian_workspace_(model.jacobian()),
      root_workspace_(model.roots()),
      truth_workspace_(model.truth()),
      fallback_modes_(model.relations().size(), 0.0),
      ctx_(make_context()) {
  const auto n = static_cast<sunindextype>(model.size());
  y_.reset(N_VNew_Serial(n, ctx_.get()));
  yp_.reset(N_VNew_Serial(n, ctx_.get()));
  id_.reset(N_VNew_Serial(n, ctx_.get()));
  if (!y_ || !yp_ || !id_) throw std::runtime_error("SUNDIALS: out of memory");
  // Fused vector operations: IDA's interpolation to every output time
  // (N_VLinearCombination over the history) becomes one pass instead of k; IDA's own
  // vectors are clones of y_ and inherit this.
  N_VEnableFusedOps_Serial(y_.get(), SUNTRUE);
  N_VEnableFusedOps_Serial(yp_.get(), SUNTRUE);
  // ... and compiled kernels instead of the library's unoptimised ones (serial_kernels.h).
  use_compiled_serial_kernels(y_.get());
  use_compiled_serial_kernels(yp_.get());
  use_compiled_serial_kernels(id_.get());
  N_VConst(0.0, yp_.get());
  double* id = N_VGetArrayPointer(id_.get());
  for (std::size_t i = 0; i < model.size(); ++i)
    id[i] = model.dae().unknowns[i].differential ? 1.0 : 0.0;

  switch (options.linear_solver) {
    case LinearSolverKind::Dense: sparse_ = false; break;
    case LinearSolverKind::Sparse: sparse_ = true; break;
    case LinearSolverKind::Automatic: sparse_ = model.size() >= options.sparse_threshold; break;
  }
  if (sparse_) {
    const auto nnz = static_cast<sunindextype>(std::max<std::size_t>(1, model.jacobian_entries().size()));
    A_.reset(SUNSparseMatrix(n, n, nnz, CSC_MAT, ctx_.get()));
    if (A_) ls_.reset(SUNLinSol_KLU(y_.get(), A_.get(), ctx_.get()));
    if (ls_ && options.klu_pivot_every_setup) pivot_at_every_setup(ls_.get());
    linear_name_ = "klu";
  } else {
    A_.reset(SUNDenseMatrix(n, n, ctx_.get()));
    if (A_) ls_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx_.get()));
    linear_name_ = "dense";
  }
  if (!A_ || !ls_) throw std::runtime_error("SUNDIALS: cannot create the linear solver");

  mem_.reset(IDACreate(ctx_.get()));
  if (!mem_) throw std::runtime_error("SUNDIALS: IDACreate failed");
  void* mem = mem_.get();
  check(IDASetErrHandlerFn(mem, error_cb, this), "error handler");
  check(IDASetUserData(mem, this), "user data");
}

double* IdaIntegrator::y() { return N_VGetArrayPointer(y_.get()); }
double* IdaIntegrator::yp() { return N_VGetArrayPointer(yp_.get()); }

bool IdaIntegrator::stop_requested() const {
  return options_.stop_request && options_.stop_request->load(std::memory_order_relaxed) != 0;
}

bool IdaIntegrator::restart(double t, double tout1, const HeldSignals& held) {
  const Holding holding(*this, held);
  void* mem = mem_.get();
  last_error_.clear();
  if (!initialised_) {
    check(IDAInit(mem, residual_cb, t, y_.get(), yp_.get()), "IDAInit");
    // IDA's own Newton convergence test carries its rate estimate from one step to the
    // next; once a (nearly linear) step converged fast, the next step's first correction
    // is accepted however large it is.  With the algebraic unknowns out of the error
    // test nothing catches that: the multibody models' constraint forces then ring
    // from step to step (a 4-link arm showed residuals of 0.1 in accepted steps and
    // drive torques off by 10%).  Same Newton, but each step's test starts afresh
    // (newton_converged).
    if (options_.fresh_newton_rate) {
      nls_.reset(SUNNonlinSol_Newton(y_.get(), ctx_.get()));
      if (!nls_) throw std::runtime_error("SUNDIALS: cannot create the Newton solver");
      check(IDASetNonlinearSolver(mem, nls_.get()), "nonlinear solver");
      if (SUNNonlinSolSetConvTestFn(nls_.get(), newton_test_cb, this) != SUN_NLS_SUCCESS)
        throw std::runtime_error("IDA setup failed: Newton convergence test");
    }
    check(IDASStolerances(mem, options_.rtol, options_.atol), "tolerances");
    check(IDASetLinearSolver(mem, ls_.get(), A_.get()), "linear solver");
    check(IDASetJacFn(mem, jacobian_cb), "Jacobian");
    check(IDASetId(mem, id_.get()), "id");
    check(IDASetSuppressAlg(mem, options_.suppress_algebraic ? SUNTRUE : SUNFALSE), "suppress");
    check(IDASetMaxNumSteps(mem, options_.max_steps_per_output), "max steps");
    if (options_.max_step) check(IDASetMaxStep(mem, *options_.max_step), "max step");
    if (!model_.relations().empty()) {
      check(IDARootInit(mem, static_cast<int>(model_.relations().size()), root_cb), "roots");
      check(IDASetNoInactiveRootWarn(mem), "root warnings");
    }
    initialised_ = true;
  } else {
    check(IDAReInit(mem, t, y_.get(), yp_.get()), "IDAReInit");
  }
  // IDAReInit zeroes IDA's own counters; the linear solver's (Jacobian evaluations) are
  // zeroed when IDACalcIC next initialises it, so their baseline is 0.
  baseline_ = read_counters();
  baseline_.jac = 0;
  const int flag = IDACalcIC(mem, IDA_YA_YDP_INIT, tout1);
  if (flag < 0) {
    if (last_error_.empty()) last_error_ = IDAGetReturnFlagName(flag);
    return false;
  }
  IDAGetConsistentIC(mem, y_.get(), yp_.get());
  return true;
}

int IdaIntegrator::advance(double tout, double& tret, const HeldSignals& held) {
  const Holding holding(*this, held);
  return IDASolve(mem_.get(), tout, &tret, y_.get(), yp_.get(), IDA_NORMAL);
}

int IdaIntegrator::step(double tout, double& tret, const HeldSignals& held) {
  const Holding holding(*this, held);
  return IDASolve(mem_.get(), tout, &tret, y_.get(), yp_.get(), IDA_ONE_STEP);
}

void IdaIntegrator::set_stop_time(double t) { check(IDASetStopTime(mem_.get(), t), "stop time"); }

void IdaIntegrator::load_polynomial(StepPolynomial& p) {
  void* mem = mem_.get();
  int order = 1;
  double tn = 0.0;
  IDAGetLastOrder(mem, &order);
  IDAGetCurrentTime(mem, &tn);
  if (!dky_) dky_.reset(N_VClone(y_.get()));
  const std::size_t n = model_.size();
  p.reset(n, order, tn);
  double factorial = 1.0;
  for (int k = 0; k <= order; ++k) {
    if (k > 0) factorial *= static_cast<double>(k);
    check(IDAGetDky(mem, tn, k, dky_.get()), "IDAGetDky");
    const double* d = N_VGetArrayPointer(dky_.get());
    for (std::size_t i = 0; i < n; ++i) p.at(i, k) = d[i] / factorial;
  }
}

std::vector<int> IdaIntegrator::roots_found() {
  std::vector<int> r(model_.relations().size(), 0);
  if (!r.empty()) IDAGetRootInfo(mem_.get(), r.data());
  return r;
}

IdaIntegrator::Counters IdaIntegrator::read_counters() const {
  Counters c;
  void* mem = mem_.get();
  IDAGetNumSteps(mem, &c.steps);
  IDAGetNumResEvals(mem, &c.res);
  IDAGetNumJacEvals(mem, &c.jac);
  IDAGetNumLinSolvSetups(mem, &c.setups);
  IDAGetNumNonlinSolvIters(mem, &c.nni);
  IDAGetNumNonlinSolvConvFails(mem, &c.ncf);
  IDAGetNumErrTestFails(mem, &c.etf);
  if (!model_.relations().empty()) IDAGetNumGEvals(mem, &c.ge);
  return c;
}

void IdaIntegrator::add_counters(RunStats& s) {
  if (!initialised_) return;
  // IDAReInit zeroes IDA's counters; the baseline taken right after each restart makes
  // the sum right whether or not a counter was reset.
  const Counters c = read_counters();
  s.steps += c.steps - baseline_.steps;
  s.residual_evals += c.res - baseline_.res;
  s.jacobian_evals += c.jac - baseline_.jac;
  s.linear_setups += c.setups - baseline_.setups;
  s.nonlinear_iters += c.nni - baseline_.nni;
  s.nonlinear_fails += c.ncf - baseline_.ncf;
  s.error_test_fails += c.etf - baseline_.etf;
  s.root_evals += c.ge - baseline_.ge;
  baseline_ = c;
}

// IDA's criterion (the correction norm, in IDA's error weights, times the estimated
// rate/(1 - rate), within tol), except that the rate is estimated within this step
// only: before a second iteration it is taken as 20/21 (IDA's own choice right after a
// fresh Jacobian), so a first correction passes only if it is already 20 times below tol.
int IdaIntegrator::newton_converged(int iteration, double correction_norm, double tol) {
  if (iteration == 0) {
    first_correction_ = correction_norm;
    return 20.0 * correction_norm <= tol ? SUN_NLS_SUCCESS : SUN_NLS_CONTINUE;
  }
  if (!(first_correction_ > 0.0)) return SUN_NLS_SUCCESS;  // the first correction was zero
  const double rate = std::pow(correction_norm / first_correction_, 1.0 / iteration);
  if (rate > 0.9) return SUN_NLS_CONV_RECVR;  // diverging or too slow: IDA refreshes the Jacobian
  return rate / (1.0 - rate) * correction_norm <= tol ? SUN_NLS_SUCCESS : SUN_NLS_CONTINUE;
}

// A branch held by its mode can be undefined past its relation's boundary (k max(d, 0)^1.5
// is NaN in the mode d >= 0 once d < 0): IDA cannot then complete a step across the
// root, and halves its steps towards it until they vanish.  At such a point the
// relations' own values select the branches that are defined there; root finding still
// locates the crossing inside the step, and the restart there switches the modes.
bool IdaIntegrator::modes_holding_at(double t, const double* y, const double* yp) {
  if (fallback_modes_.empty()) return false;
  truth_workspace_.run(at(t, y, yp));
  bool differ = false;
  for (std::size_t k = 0; k < fallback_modes_.size(); ++k) {
    fallback_modes_[k] = truth_workspace_.root(k);
    differ = differ || fallback_modes_[k] != held_.modes[k];
  }
  return differ;
}

int IdaIntegrator::residual(double t, const double* y, const double* yp, double* r) {
  if (stop_requested()) return -1;
  const auto run = [&](const double* modes) {
    residual_workspace_.run({t, y, yp, held_.inputs, modes});
    bool finite = true;
    for (std::size_t i = 0; i < residual_workspace_.roots(); ++i) {
      r[i] = residual_workspace_.root(i);
      finite = finite && std::isfinite(r[i]);
    }
    return finite;
  };
  if (run(held_.modes) || (modes_holding_at(t, y, yp) && run(fallback_modes_.data()))) return 0;
  for (std::size_t i = 0; i < residual_workspace_.roots() && !nonfinite_.seen; ++i)
    if (!std::isfinite(r[i])) nonfinite_ = {true, i, t, r[i]};
  return 1;  // recoverable: IDA retries with a smaller step
}

double IdaIntegrator::last_step() const {
  double h = 0.0;
  IDAGetLastStep(mem_.get(), &h);
  return h;
}

std::vector<std::size_t> IdaIntegrator::largest_errors(std::size_t count) {
  const std::size_t n = model_.size();
  std::vector<std::size_t> order;
  if (!initialised_ || n == 0) return order;
  VectorHandle ele(N_VClone(y_.get())), ewt(N_VClone(y_.get()));
  if (!ele || !ewt || IDAGetEstLocalErrors(mem_.get(), ele.get()) < 0 ||
      IDAGetErrWeights(mem_.get(), ewt.get()) < 0)
    return order;
  const double* e = N_VGetArrayPointer(ele.get());
  const double* w = N_VGetArrayPointer(ewt.get());
  std::vector<double> share(n);
  // With the algebraic unknowns out of the error test, their estimates decide nothing.
  const double* id = N_VGetArrayPointer(id_.get());
  for (std::size_t i = 0; i < n; ++i)
    share[i] = options_.suppress_algebraic && id[i] == 0.0 ? 0.0 : std::fabs(e[i] * w[i]);
  for (std::size_t i = 0; i < n; ++i) order.push_back(i);
  const std::size_t k = std::min(count, n);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](std::size_t a, std::size_t b) { return share[a] > share[b]; });
  order.resize(k);
  return order;
}

int IdaIntegrator::jacobian(double t, double cj, const double* y, const double* yp, SUNMatrix J) {
  jacobian_workspace_.run(at(t, y, yp));
  const auto& entries = model_.jacobian_entries();
  auto value = [&](const dae::JacobianEntry& e) {
    double v = 0.0;
    if (e.dy != dae::JacobianEntry::kZero) v += jacobian_workspace_[e.dy];
    if (e.dyp != dae::JacobianEntry::kZero) v += cj * jacobian_workspace_[e.dyp];
    return v;
  };
  // Fills J; false if an entry is inf or NaN.
  auto fill = [&] {
    bool finite = true;
    if (sparse_) {
      sunindextype* colptr = SUNSparseMatrix_IndexPointers(J);
      sunindextype* rowval = SUNSparseMatrix_IndexValues(J);
      double* data = SUNSparseMatrix_Data(J);
      const auto& starts = model_.column_starts();
      for (std::size_t c = 0; c < starts.size(); ++c) colptr[c] = starts[c];
      for (std::size_t k = 0; k < entries.size(); ++k) {
        rowval[k] = entries[k].row;
        data[k] = value(entries[k]);
        finite = finite && std::isfinite(data[k]);
      }
    } else {
      SUNMatZero(J);
      double** cols = SUNDenseMatrix_Cols(J);
      for (const dae::JacobianEntry& e : entries) {
        cols[e.col][e.row] = value(e);
        finite = finite && std::isfinite(cols[e.col][e.row]);
      }
    }
    return finite;
  };
  // As in residual(): past a relation's boundary the held branch may be undefined.
  if (!fill() && modes_holding_at(t, y, yp)) {
    jacobian_workspace_.run({t, y, yp, held_.inputs, fallback_modes_.data()});
    fill();
  }
  return 0;
}

int IdaIntegrator::root_functions(double t, const double* y, const double* yp, double* g) {
  root_workspace_.run(at(t, y, yp));
  for (std::size_t i = 0; i < root_workspace_.roots(); ++i) g[i] = root_workspace_.root(i);
  return 0;
}

void IdaIntegrator::error(int code, const char* function, const char* message) {
  if (code >= 0) return;  // warnings: the run loop reports what matters
  last_error_ = std::string(function) + ": " + message;
  while (!last_error_.empty() && last_error_.back() == ' ') last_error_.pop_back();
}

}  // namespace bondsim::solve
