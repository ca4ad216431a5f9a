#pragma once
// The start of a run with `initial equation`s or `initial steady`: before the usual
// consistent initialisation, one Newton solve at t0 for every unknown and the derivatives
// of the differential ones, from the model's equations and
//  - `initial steady`: der(x) = 0 for every differential unknown x, or
//  - the initial equations, plus the start value of every differential unknown that no
//    initial equation reads (an initial equation frees the start values of the states it
//    reads; there must be as many initial equations as states they free).
// The Jacobian is taken by forward differences (once per iteration): the solve runs once,
// on systems where the iteration count, not its cost, matters.

#include <string>
#include <vector>

#include "bondsim/dae/compiled.h"

namespace bondsim::solve {

class InitialConditions {
 public:
  explicit InitialConditions(const dae::CompiledDae& model);

  bool active() const;
  // Solves in place; returns an empty string, or why it failed (naming the place).
  std::string solve(double t, double* y, double* yp, const double* u, const double* modes);

 private:
  // The residuals of the combined system at z = (y, yp of the differential unknowns).
  void residuals(double t, const std::vector<double>& z, const std::vector<double>& start, const double* u,
                 const double* modes, std::vector<double>& r);

  const dae::CompiledDae& model_;
  std::vector<std::uint32_t> differential_;  // slots whose derivative is an unknown here
  std::vector<bool> freed_;                   // per differential_ entry: start value not kept
  dae::TapeWorkspace residual_, initial_;
  std::vector<double> y_, yp_;
};

}  // namespace bondsim::solve
