// RAII owners for SUNDIALS objects and the one place their return codes are checked.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>

namespace blocksim::sundials_support {

struct VectorDeleter {
  void operator()(_generic_N_Vector* v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(_generic_SUNLinearSolver* s) const { SUNLinSolFree(s); }
};
using Vector = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using Matrix = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolver = std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter>;

// Throws SolverError("CALL failed at t = T: FLAG_NAME (detail)") when flag < 0.
// `flag_name` turns the code into its name (CVodeGetReturnFlagName, ...).
void check(int flag, const char* call, double t, char* (*flag_name)(long), const std::string& detail = "");
// Throws when a constructor returned null.
void check_created(const void* object, const char* call);

}  // namespace blocksim::sundials_support
