#pragma once
// Explicit elimination: an algebraic unknown that an equation gives explicitly,
//   x = g(other unknowns)      (x appearing once in the equation, as a term c*x of its
//                               top-level sum: a constitutive law e = R f, an effort
//                               balance, a port flow a.f = R (v + w x rho), ...),
// is replaced by g everywhere and the equation goes.  After alias elimination this is
// the second shrinking step; it keeps the unknowns IDA iterates on to the states and
// the algebraic unknowns that are really implicit (constraint forces).  It also keeps
// index reduction from turning such unknowns into states of their own: a port flow
// that is an explicit function of velocities is differentiated through g instead.
//
// Equations are visited in order of increasing size (constitutive laws before junction
// balances); an unknown is never defined twice, and a definition that would make a
// cycle through earlier ones is skipped.  An unknown used in many equations whose
// definition involves many unknowns is kept (substituting it would densify the
// Jacobian more than it saves).

#include <cstdint>
#include <vector>

#include "bondsim/dae/expr.h"

namespace bondsim::dae {

struct ExplicitResult {
  std::vector<bool> eliminated;       // per unknown (the System's numbering)
  std::vector<ExprId> value;          // per unknown: what it equals (Var(v) if kept)
  std::vector<bool> removed;          // per equation (of the input list)
  std::vector<std::int64_t> defined_by;  // per unknown: the equation that defined it, or -1
  std::vector<ExprId> residuals;      // every equation after substitution (removed ones too)
  std::size_t count = 0;
};

// residuals: over Var/Der leaves of the System's unknowns; active[v]: v is an unknown
// still in the system; differentiated[v]: der(v) appears in some residual; keep[v]: do
// not eliminate v (outputs ask for der(v)).
ExplicitResult eliminate_explicit(ExprPool& pool, const std::vector<ExprId>& residuals,
                                  const std::vector<bool>& active,
                                  const std::vector<bool>& differentiated,
                                  const std::vector<bool>& keep);

}  // namespace bondsim::dae
