#pragma once
// SUNDIALS' KLU solver pivots only at its first factorisation after an initialisation
// (each IDAReInit): every later setup refactors with the same pivot sequence
// (klu_refactor) and pivots afresh only when KLU's cheap reciprocal condition estimate
// falls below eps^(2/3).  A pivot that was large when chosen can become tiny as the
// iteration matrix changes with cj and the state, and the factors then grow without
// tripping that test (tests/solve/test_klu_pivoting.cpp).  This replaces the setup by a
// fresh factorisation with partial pivoting each time, on the symbolic analysis
// (ordering) of the first one, which the fixed sparsity pattern keeps valid.  Opt-in
// (SolverOptions::klu_pivot_every_setup; docs/solver.md gives the measurements).

#include <sundials/sundials_linearsolver.h>

namespace bondsim::solve {

// `klu` must come from SUNLinSol_KLU; call before handing it to IDA.
void pivot_at_every_setup(SUNLinearSolver klu);

}  // namespace bondsim::solve
