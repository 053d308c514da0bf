// The solver back-ends behind make_solver (framework/solvers/solver.h), one source
// file each. Callers choose a back-end through SolverOptions::method; these are for
// make_solver and the back-ends' own tests.
#pragma once

#include <memory>

#include "framework/solvers/solver.h"

namespace blocksim {

std::unique_ptr<Solver> make_cvode_solver(const SolverOptions& options, OdeProblem& problem);  // cvode_solver.cpp
std::unique_ptr<Solver> make_rk4_solver(const SolverOptions& options, OdeProblem& problem);    // rk4_solver.cpp

}  // namespace blocksim
