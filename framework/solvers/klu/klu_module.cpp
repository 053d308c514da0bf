// The module "klu" (framework/solvers/klu_linear_solver.h).
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "framework/module_entry.h"
#include "framework/solvers/klu_linear_solver.h"

namespace blocksim {
namespace {

SUNMatrix csc_matrix(sunindextype n, sunindextype nonzeros, SUNContext ctx) {
  return SUNSparseMatrix(n, n, nonzeros, CSC_MAT, ctx);
}

SUNLinearSolver klu_solver(N_Vector y, SUNMatrix matrix, SUNContext ctx) { return SUNLinSol_KLU(y, matrix, ctx); }

constexpr KluModule kKluModule{csc_matrix, klu_solver};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(klu, blocksim::kKluModule)
