#pragma once
// Puts the differential unknowns on the constraints that index reduction left over:
// find x with C(t, x) = 0 that changes x least from a target s, in the weighted norm
//   minimise sum_i w_i (x_i - s_i)^2  subject to  C(t, x) = 0.
// Each Gauss-Newton step solves the linearised problem exactly with a minimum-norm
// least-squares solve (complete orthogonal decomposition), which also copes with
// redundant constraints.  At t0 the weights make the model's fixed start values stick
// and let the free ones move; at restarts every state weighs the same, which removes the
// drift accumulated since the last restart.

#include <string>
#include <vector>

#include "bondsim/dae/compiled.h"

namespace bondsim::solve {

struct ProjectionResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;         // max |C_i| at the end
  std::size_t worst = 0;         // index of that constraint
};

class ConstraintProjection {
 public:
  explicit ConstraintProjection(const dae::CompiledDae& model);

  bool empty() const { return m_ == 0; }

  // y: all unknowns (only the differential ones move).  target and weight are per state
  // (CompiledDae::states() order); an infinite weight holds that state where it is.
  // tol: absolute tolerance on max |C_i|.
  ProjectionResult project(double t, double* y, const double* yp, const double* inputs,
                           const double* modes, const std::vector<double>& target,
                           const std::vector<double>& weight, double tol);

  // max |C_i(t, y)| and its index, without moving anything.
  ProjectionResult measure(double t, const double* y, const double* yp, const double* inputs,
                           const double* modes);

 private:
  const dae::CompiledDae& model_;
  std::size_t m_ = 0, ns_ = 0;
  dae::TapeWorkspace constraint_workspace_, jacobian_workspace_;
};

}  // namespace bondsim::solve
