#pragma once
// Alias elimination: a bond graph yields many trivial equations (a 1-junction makes all
// its flows equal, a 0-junction its efforts; an I element's effort is der(p)).  Removing
// them before the structural analysis shrinks the system IDA sees several times over.
//
// Recognised equations (x, y unknowns, c a constant):
//   x = y, x = -y          (x - y = 0, x + y = 0)   -> x replaced by +-y
//   x = c                  (x - c = 0, x + c = 0, x = 0)
//   y = der(x), y = -der(x)                          -> y replaced by +-der(x)
// The last one only when y itself is never differentiated (der(der(x)) has no leaf).
// Which of x, y survives: a differentiated unknown before an algebraic one, one with a
// fixed start value before one without, then the one declared first.

#include <cstdint>
#include <string>
#include <vector>

#include "bondsim/dae/system.h"

namespace bondsim::dae {

struct AliasResult {
  std::vector<Variable> vars;       // the System's variables, starts moved to survivors
  std::vector<bool> eliminated;     // per variable
  std::vector<ExprId> value;        // per variable: what it equals, in the System's leaves
  std::vector<ExprId> der_value;    // per variable: what its derivative equals, or
                                    // Der(kNoDerivative) when it has none
  static constexpr std::uint32_t kNoDerivative = 0xffffffffu;
  std::vector<std::size_t> kept;    // indices of the equations that remain
  std::vector<ExprId> residuals;    // their residuals after substitution (parallel to kept)
  std::vector<std::size_t> removed; // indices of the alias equations
  // Per variable: the alias equations that eliminated it, along its chain of aliases to
  // the survivor (empty if kept).  Diagnostics show them with the equations they fed.
  std::vector<std::vector<std::size_t>> eliminated_by;
  std::vector<std::string> warnings;
  std::size_t eliminated_count() const;
};

// Rewrites sys's equations in `pool` (a copy of sys.pool that the caller owns).
AliasResult eliminate_aliases(const System& sys, ExprPool& pool);

}  // namespace bondsim::dae
