#pragma once
// Symbolic differentiation in the expression pool (forward mode, memoised).
//
// One routine serves every derivative the engine takes; only the leaf rule differs:
//  - partial derivatives dF/d(leaf) for the analytic Jacobian (leaf = a Var or Der node),
//  - the total time derivative dF/dt for index reduction, where the derivative of each
//    unknown is itself an unknown chosen by the caller (the next derivative order),
//  - der() of an expression in a model, at elaboration (model_time_derivative).
// Relations (and the logic built on them) are piecewise constant: the solver holds
// their truth value fixed between events, so their derivative is zero and
// d/dx if(c, a, b) = if(c, da, db); the condition c itself is never differentiated.

#include <cstdint>
#include <functional>
#include <unordered_map>

#include "bondsim/dae/expr.h"

namespace bondsim::dae {

class Differentiator {
 public:
  // leaf_derivative(node) gives the derivative of a leaf node (Var, Der, Input, Time);
  // it is called once per distinct leaf and the result is memoised with the rest.
  using LeafDerivative = std::function<ExprId(ExprId leaf)>;

  Differentiator(ExprPool& pool, LeafDerivative leaf_derivative);

  ExprId derivative(ExprId e);

 private:
  ExprId rule(ExprId e);

  ExprPool& pool_;
  LeafDerivative leaf_derivative_;
  std::unordered_map<ExprId, ExprId> memo_;
};

// The total time derivative of a model's own expressions (der() of an expression in a
// model, e.g. der(m.p) with p = I*f): d/dt Var(i) = Der(i), d/dt t = 1, and inputs are
// piecewise constant (derivative 0).  An expression that already holds a Der cannot be
// differentiated again: derivative() throws std::domain_error.
Differentiator model_time_derivative(ExprPool& pool);

// Partial derivatives with respect to single leaves; memo shared across calls with the
// same leaf, so the Jacobian of many equations that share sub-expressions stays small.
class PartialDerivatives {
 public:
  explicit PartialDerivatives(ExprPool& pool) : pool_(pool) {}
  // d e / d leaf, where leaf is the node id of a Var, Der, Input or Time leaf.
  ExprId partial(ExprId e, ExprId leaf);

 private:
  ExprPool& pool_;
  std::unordered_map<ExprId, Differentiator> by_leaf_;
};

}  // namespace bondsim::dae
