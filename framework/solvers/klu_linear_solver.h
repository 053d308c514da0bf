// The sparse direct linear solver of CVODE's Newton iterations (`--linear-solver klu`,
// or `auto` on a large sparse model: solver.h): SUNDIALS' KLU on a compressed-sparse-
// column matrix, in the module "klu" (framework/solvers/klu/, framework/module.h), so
// that a dense or banded run never maps KLU and SuiteSparse (seven libraries).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace blocksim {

// The module's table. Both return nullptr when SUNDIALS cannot create the object.
struct KluModule {
  SUNMatrix (*csc_matrix)(sunindextype n, sunindextype nonzeros, SUNContext ctx);  // n x n, CSC
  SUNLinearSolver (*solver)(N_Vector y, SUNMatrix matrix, SUNContext ctx);
};

}  // namespace blocksim
