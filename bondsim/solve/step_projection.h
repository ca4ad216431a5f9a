#pragma once
// Puts the states back onto the constraints after every accepted step, so that what
// index reduction dropped (and what the model declares `invariant`) does not drift with
// the integration error.  Once the largest residual passes a trigger (the simulator's:
// atol), Gauss-Newton corrections
//   dx = -S A' (A A')^-1 C(x),   A = J S,   S = diag(1 + |x_i|)  (0 for a held state),
// the least change of the differential unknowns, in the restarts' weighted norm, that
// removes the linearised residual, take it below a tolerance.  A step adds drift of the order of its local error,
// so the correction is tiny and a factorisation from an earlier point does: it is kept
// from step to step and refreshed (Jacobian and LDL' of A A' at the current point)
// only when one correction with it fails to halve max |C|.  Redundant constraints make
// A A' singular; then a complete orthogonal decomposition of A gives the minimum-norm
// correction instead.
// Held states (an invariant's `given`, System::held_states) do not move: a joint angle
// integrated from its prescribed rate is more accurate than the body orientations the
// invariant ties to it.  Constraints without a movable state (a flow source's law,
// der(q) = f(t)) are left to IDA.

#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "bondsim/dae/compiled.h"

namespace bondsim::solve {

struct StepProjectionResult {
  bool corrected = false;   // the states moved
  bool refreshed = false;   // the factorisation was recomputed
  double before = 0.0, after = 0.0;  // max |C_i| over the movable constraints
  // max |C_i| over every constraint at the end, and which one (the drift --stats shows).
  double drift = 0.0;
  std::size_t worst = 0;
};

class StepProjection {
 public:
  explicit StepProjection(const dae::CompiledDae& model);

  bool empty() const { return rows_.empty(); }

  // y: all unknowns at time t (only the differential ones move).  Nothing moves while
  // max |C_i| <= trigger; above it, corrections take it to tol (both absolute).
  StepProjectionResult correct(double t, double* y, const double* yp, const double* inputs, const double* modes,
                               double trigger, double tol);
  // The next correction refactorises (after a restart: the modes and inputs the
  // Jacobian reads may have changed).
  void invalidate() { valid_ = false; }

 private:
  StepProjectionResult correct_movable(double t, double* y, const double* yp, const double* inputs,
                                       const double* modes, double trigger, double tol);
  double residual(double t, const double* y, const double* yp, const double* inputs, const double* modes);
  void refresh(double t, const double* y, const double* yp, const double* inputs, const double* modes);
  void solve_correction();  // dx_ from c_

  const dae::CompiledDae& model_;
  std::vector<std::size_t> rows_;          // constraints with a movable state
  std::vector<Eigen::Index> position_;     // constraint -> index in rows_, or -1
  std::vector<bool> held_;                 // per state
  dae::TapeWorkspace constraint_workspace_, jacobian_workspace_;
  Eigen::VectorXd scale_;                  // S
  Eigen::SparseMatrix<double> A_;          // J S
  Eigen::LDLT<Eigen::MatrixXd> normal_;    // of A A' (dense, with pivoting)
  Eigen::MatrixXd dense_correction_;       // S A^+, when A A' is singular
  bool dense_ = false;
  Eigen::VectorXd c_, dx_, start_, z_;
  bool valid_ = false;
};

}  // namespace bondsim::solve
