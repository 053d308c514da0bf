// The compiled model as the solver's ODE (framework/solvers/solver.h); its DAE twin,
// for models with algebraic loops, is framework/simulation/model_dae.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/jacobian/analytic_jacobian.h"
#include "framework/jacobian/jacobian_sparsity.h"
#include "framework/model/compiled_model.h"
#include "framework/solvers/solver.h"

namespace blocksim {

// The compiled model as the solver's ODE. A non-finite value is reported as
// recoverable so CVODE may retry with a smaller step; if it cannot, the model's
// record of the value names the block and port.
class ModelOde : public OdeProblem {
 public:
  explicit ModelOde(CompiledModel& m) : model_(m) {}
  int size() const override { return model_.num_states(); }
  int rhs(double t, const double* x, double* dx) override {
    return model_.compute_derivatives(t, x, dx) ? 0 : 1;
  }
  const std::vector<double>& nominals() const override { return model_.state_nominals(); }
  const std::vector<std::string>& state_names() const override { return model_.state_names(); }
  // The surfaces, when zero-crossing detection is on.
  void enable_roots(bool on) { roots_ = on && model_.num_zero_crossings() > 0; }
  int num_roots() const override { return roots_ ? model_.num_zero_crossings() : 0; }
  int roots(double t, const double* x, double* g) override {
    return model_.compute_zero_crossings(t, x, g) ? 0 : -1;
  }
  const std::vector<int>& root_directions() const override { return model_.zero_crossing_directions(); }
  // Built when a band or sparse linear solver first asks.
  const SparsityPattern* jacobian_pattern() override {
    if (!pattern_) pattern_ = jacobian_sparsity(model_);
    return &*pattern_;
  }
  std::string analytic_jacobian_unavailable() override { return AnalyticJacobian::unavailable_reason(model_); }
  // Built on the pattern when the solver first asks.
  int analytic_jacobian(double t, const double* x, double* values) override {
    if (!analytic_) analytic_.emplace(model_, *jacobian_pattern());
    return analytic_->evaluate(t, x, values) ? 0 : 1;
  }

 private:
  CompiledModel& model_;
  std::optional<SparsityPattern> pattern_;
  std::optional<AnalyticJacobian> analytic_;
  bool roots_ = false;
};

}  // namespace blocksim
