#pragma once
// The total time derivative of an expression, d/dt f(t, y, u) = df/dt + sum df/dy_i y_i',
// built in the same pool.  Inputs are piecewise constant (derivative 0); a relation
// has derivative 0 inside a mode, so if(c, a, b)' = if(c, a', b').  Used for der() of
// expressions in model equations (e.g. der(m.p) with p = I*f).  An expression that
// already holds a der() cannot be differentiated again (throws std::domain_error).

#include <unordered_map>

#include "bondsim/dae/expr.h"

namespace bondsim::graph {

class TimeDerivative {
 public:
  explicit TimeDerivative(dae::ExprPool& pool) : pool_(pool) {}
  dae::ExprId operator()(dae::ExprId id);

 private:
  dae::ExprPool& pool_;
  std::unordered_map<dae::ExprId, dae::ExprId> memo_;
};

}  // namespace bondsim::graph
