#include "bondsim/solve/klu_pivoting.h"

#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace bondsim::solve {

namespace {

// The library's own setup, for the first factorisation (symbolic analysis and all).
int (*library_setup)(SUNLinearSolver, SUNMatrix) = nullptr;

int setup_with_pivoting(SUNLinearSolver s, SUNMatrix a) {
  auto* c = static_cast<SUNLinearSolverContent_KLU>(s->content);
  if (c->first_factorize || !c->symbolic || SUNMatGetID(a) != SUNMATRIX_SPARSE) return library_setup(s, a);
  if (c->numeric) sun_klu_free_numeric(&c->numeric, &c->common);
  c->numeric = sun_klu_factor(SUNSparseMatrix_IndexPointers(a), SUNSparseMatrix_IndexValues(a),
                              SUNSparseMatrix_Data(a), c->symbolic, &c->common);
  // A singular matrix is recoverable for IDA (it retries with a smaller step), as in the
  // library's own refactorisation.
  c->last_flag = c->numeric ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;
  return c->last_flag;
}

}  // namespace

void pivot_at_every_setup(SUNLinearSolver klu) {
  library_setup = klu->ops->setup;
  klu->ops->setup = setup_with_pivoting;
}

}  // namespace bondsim::solve
