#pragma once
// Pantelides' algorithm: which equations must be differentiated, and how often, so that
// the highest derivatives can be matched one-to-one to equations (structural index <= 1).
//
// It works in an "extended" numbering where every derivative order of an unknown is an
// unknown of its own: Var(i) leaves name extended unknowns, never Der leaves.  The
// caller supplies the equations in that numbering; differentiating an equation creates
// the next derivative of each unknown it contains on demand.

#include <cstdint>
#include <vector>

#include "bondsim/dae/expr.h"

namespace bondsim::dae {

struct ExtUnknown {
  std::uint32_t base = 0;   // the model's unknown this is a derivative of
  std::uint32_t order = 0;  // derivative order
  std::int64_t derivative = -1;  // extended unknown that is d/dt of this one, or -1
};

struct ExtEquation {
  ExprId residual = 0;
  std::uint32_t origin = 0;     // the equation it was differentiated from (order 0)
  std::uint32_t order = 0;      // times differentiated
  std::int64_t derivative = -1; // extended equation that is d/dt of this one, or -1
  std::vector<std::uint32_t> unknowns;  // incident extended unknowns
};

struct IndexReduction {
  std::vector<ExtUnknown> unknowns;
  std::vector<ExtEquation> equations;
  // assign[u] = equation matched to extended unknown u (only for highest derivatives).
  std::vector<std::int64_t> assign;
  std::size_t differentiations = 0;  // equations created by differentiation
};

// equations: residuals over Var leaves of the extended numbering, origin = position.
// unknowns: the initial extended unknowns (orders 0 and 1, with derivative links).
// Throws std::runtime_error if the algorithm does not terminate within a generous
// bound (it always terminates when the undifferentiated structure has a perfect
// matching, which the caller checks first).
IndexReduction pantelides(ExprPool& pool, std::vector<ExprId> equations,
                          std::vector<ExtUnknown> unknowns);

}  // namespace bondsim::dae
