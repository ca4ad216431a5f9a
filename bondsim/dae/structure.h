#pragma once
// The structural check before index reduction: every equation must be matched to one
// unknown of its own (x and der(x) counting as one unknown).  When no such matching
// exists the model has no unique solution; the error names the equations of the
// over- or under-determined part with their FILE:LINE:COL and the unknowns involved.

#include <string>
#include <vector>

#include "bondsim/dae/matching.h"
#include "bondsim/dae/system.h"

namespace bondsim::dae {

struct EquationInfo {
  std::string origin;  // element path and role
  SourceLoc where;
  std::string text;    // "0 = <residual>"
  // Alias equations whose substitution shaped this one (they were removed before the
  // check, but they are part of the conflict when this equation is in it).
  std::vector<EquationInfo> through;
};

struct UnknownInfo {
  std::string name;
  SourceLoc where;
};

// Throws SourceError if g has no perfect matching.  Returns the matching otherwise.
Matching check_structure(const Bipartite& g, const std::vector<EquationInfo>& eqs,
                         const std::vector<UnknownInfo>& unknowns);

}  // namespace bondsim::dae
