// IDA backend: the model as the implicit DAE F(t, y, y') = 0 with y = [x; z], the
// differential states x and the algebraic unknowns z of torn loop signals
// (framework/model/tearing.h):
//   F_x = f(t, x, z) - x'   (the blocks' derivatives)
//   F_z = g(t, x, z) - z    (each torn signal as computed, minus its guess)
// Variable-order BDF with Newton iteration and a dense direct linear solver on a
// difference-quotient Jacobian. IDASetId marks x differential and z algebraic;
// IDACalcIC(IDA_YA_YDP_INIT) makes (z, x') consistent with x at the start and after
// every restart. Zero crossings as with CVODE: IDARootInit with each function's
// direction; an IDA_ROOT_RETURN ends the advance at the root.
// Tolerances: rtol; atol * nominal per state, atol * 1 per algebraic unknown. A torn
// signal is an arbitrary block output, and no block declares a magnitude for its
// outputs, so 1 is the neutral choice: with rtol it gives relative precision for
// large signals and absolute precision atol for small ones.
// As with CVODE (framework/solvers/cvode_solver.cpp), the residual never sees a time past
// the left side of the current stop, and output comes from IDA's interpolant.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/solvers/solver.h"

namespace blocksim {

// The DAE IDA integrates. residual returns 0 on success, > 0 for a recoverable
// failure (a non-finite value: IDA may retry with a smaller step), < 0 fatal.
class DaeProblem {
 public:
  virtual ~DaeProblem() = default;
  virtual int num_differential() const = 0;
  virtual int num_algebraic() const = 0;
  // F(t, y, y') as above, y = [x; z] (num_differential() + num_algebraic() values).
  virtual int residual(double t, const double* y, const double* yp, double* f) = 0;
  // The algebraic unknowns' current values: the start of IDACalcIC at each reset.
  virtual void algebraic(double* z) = 0;
  // Called after each advance with y at t (the values the caller records).
  virtual void accept(double t, const double* y) = 0;
  virtual const std::vector<double>& nominals() const = 0;  // per component of y
  virtual const std::vector<std::string>& names() const = 0;  // per component of y
  // For failure messages: what algebraic unknown k belongs to ("algebraic loop through ...").
  virtual std::string describe_algebraic(int k) const = 0;
  // Zero-crossing functions of (t, y), as OdeProblem's: IDARootInit locates them.
  virtual int num_roots() const { return 0; }
  virtual int roots(double /*t*/, const double* /*y*/, double* /*g*/) { return 0; }
  virtual const std::vector<int>& root_directions() const;
};

// IDA is the module "ida" (framework/solvers/ida/, framework/module.h), loaded by the
// first of these calls: a model without algebraic loops never maps libsundials_ida.
// Throws ModuleUnavailable (exit 4) when the module cannot be loaded.
std::unique_ptr<Solver> make_ida_solver(const SolverOptions& options, DaeProblem& problem);
// An ODE x' = f(t, x) as the DAE without algebraic unknowns (`--solver ida` on a
// diagram without loops, for comparison with CVODE).
std::unique_ptr<Solver> make_ida_solver(const SolverOptions& options, OdeProblem& problem);

// The module's table: the two solvers above.
struct IdaModule {
  std::unique_ptr<Solver> (*for_dae)(const SolverOptions& options, DaeProblem& problem);
  std::unique_ptr<Solver> (*for_ode)(const SolverOptions& options, OdeProblem& problem);
};

}  // namespace blocksim
