// The compiled model as IDA's DAE (framework/solvers/ida_solver.h), and which solver a model
// runs with: a diagram with algebraic loops needs IDA, the only backend that solves
// algebraic equations; without loops the default is CVODE BDF.
#pragma once

#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/solvers/ida_solver.h"

namespace blocksim {

// y = [states; loop unknowns]. After each advance the loops are solved exactly at
// IDA's interpolated states (CompiledModel::settle_loops), so that the recorded
// outputs satisfy the loop equations to rounding, not only to the tolerance, and a
// restart at a discontinuity starts from the values just after it. The zero-crossing
// functions see the loops solved the same way: a crossing is then located on the
// values the modes switch on and the restart starts from, not on IDA's approximation
// of the unknowns (which would put it a tolerance early, and find it again after
// the restart).
class ModelDae : public DaeProblem {
 public:
  explicit ModelDae(CompiledModel& model);
  int num_differential() const override { return model_.num_states(); }
  int num_algebraic() const override { return model_.num_algebraic(); }
  int residual(double t, const double* y, const double* yp, double* f) override;
  void algebraic(double* z) override { model_.get_algebraic(z); }
  void accept(double t, const double* y) override;
  const std::vector<double>& nominals() const override { return nominals_; }
  const std::vector<std::string>& names() const override { return names_; }
  std::string describe_algebraic(int k) const override;
  // The surfaces, when zero-crossing detection is on; at (t, x) with the loops solved.
  void enable_roots(bool on) { roots_ = on && model_.num_zero_crossings() > 0; }
  int num_roots() const override { return roots_ ? model_.num_zero_crossings() : 0; }
  int roots(double t, const double* y, double* g) override;
  const std::vector<int>& root_directions() const override { return model_.zero_crossing_directions(); }

 private:
  CompiledModel& model_;
  bool roots_ = false;
  std::vector<double> nominals_;
  std::vector<std::string> names_;
};

// The backend for `options.method` on this model (resolve_solver_method). Throws
// InputError for a method other than ida on a model with loops, naming the loop and
// where it is.
SolverMethod solver_method_for(const CompiledModel& model, const SolverOptions& options);

}  // namespace blocksim
