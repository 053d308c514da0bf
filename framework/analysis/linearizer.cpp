#include "framework/analysis/linearizer.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "framework/error.h"
#include "framework/history_block.h"
#include "framework/jacobian/analytic_jacobian.h"
#include "framework/jacobian/jacobian_sparsity.h"

namespace blocksim::analysis {

namespace {

// dx/dt at (t, x), the algebraic loops solved first.
void derivatives_at(CompiledModel& model, double t, const std::vector<double>& x, std::vector<double>& dx) {
  if (model.num_algebraic() > 0 && !model.settle_loops(t, x.data()))
    throw SolverError(t, "the algebraic loops do not converge at the operating point");
  if (!model.compute_derivatives(t, x.data(), dx.data())) {
    const auto& bad = model.non_finite();
    throw SolverError(t, bad ? bad->what + " is not finite at the operating point"
                             : std::string("a value is not finite at the operating point"));
  }
}

Eigen::MatrixXd central_differences(CompiledModel& model, double t, const std::vector<double>& x0) {
  const int n = model.num_states();
  Eigen::MatrixXd jac(n, n);
  std::vector<double> x = x0, up(n), down(n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(std::abs(x0[j]), model.state_nominals()[j]);
    x[j] = x0[j] + h;
    derivatives_at(model, t, x, up);
    x[j] = x0[j] - h;
    derivatives_at(model, t, x, down);
    x[j] = x0[j];
    for (int i = 0; i < n; ++i) jac(i, j) = (up[i] - down[i]) / (2 * h);
  }
  return jac;
}

Eigen::MatrixXd analytic(CompiledModel& model, double t, const std::vector<double>& x) {
  AnalyticJacobian jacobian(model, jacobian_sparsity(model));
  const SparsityPattern& pattern = jacobian.pattern();
  std::vector<double> values(static_cast<size_t>(pattern.nonzeros()));
  if (!jacobian.evaluate(t, x.data(), values.data()))
    throw SolverError(t, "a partial derivative is not finite at the operating point");
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(pattern.n, pattern.n);
  for (int col = 0; col < pattern.n; ++col)
    for (int k = pattern.col_start[col]; k < pattern.col_start[col + 1]; ++k) jac(pattern.rows[k], col) = values[k];
  return jac;
}

int state_index(const CompiledModel& model, const std::string& name) {
  const auto& names = model.state_names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// Each opening's free input d takes its signal's value at the point, so that the
// opened diagram sits at the closed loop's operating point. The signal does not
// depend on d in the same instant unless the loop was algebraic; then the fixed
// point d = S(d) is iterated.
void close_openings(CompiledModel& model, double t, const std::vector<PointState>& inputs, std::vector<double>& x) {
  std::vector<double> dx(x.size());
  for (int sweep = 0; sweep < 50; ++sweep) {
    derivatives_at(model, t, x, dx);
    double change = 0;
    for (const PointState& p : inputs) {
      if (!p.opens) continue;
      double& d = x[static_cast<size_t>(state_index(model, p.state))];
      const double s = *model.signal(p.signal);
      change = std::max(change, std::abs(s - d) / std::max(1.0, std::abs(s)));
      d = s;
    }
    if (change < 1e-12) return;
  }
  throw SolverError(t, "the opened loop's signal does not settle at the operating point (an algebraic loop)");
}

}  // namespace

std::string analytic_linearization_unavailable(const CompiledModel& model) {
  if (model.num_algebraic() > 0) return "the diagram has algebraic loops";
  for (const auto& b : model.diagram().blocks()) {
    const Block& block = *b.block;
    const bool matters = block.num_states() > 0 || (!block.inputs().empty() && !block.outputs_decl().empty());
    if (matters && !block.provides_partials() && !block.sample_time().is_discrete())
      return "block '" + b.path + "' (" + b.type + ") provides no partial derivatives";
  }
  return "";
}

std::vector<std::string> state_units(const CompiledModel& model) {
  std::map<std::string, std::string> unit_of;
  for (const auto& b : model.diagram().blocks())
    for (const auto& s : b.block->states())
      for (int e = 0; e < s.width; ++e)
        unit_of[b.path + "." + s.name + (s.width == 1 ? "" : "[" + std::to_string(e + 1) + "]")] = s.unit;
  std::vector<std::string> units;
  for (const auto& name : model.state_names()) units.push_back(unit_of[name]);
  return units;
}

Eigen::MatrixXd model_jacobian(CompiledModel& model, double t, const std::vector<double>& x,
                               const std::string& jacobian, std::string& method, std::string& reason) {
  reason = model.num_algebraic() > 0 ? "the diagram has algebraic loops" : AnalyticJacobian::unavailable_reason(model);
  if (jacobian == "analytic" && !reason.empty()) throw InputError("no analytic linearisation: " + reason);
  if (jacobian == "fd" && reason.empty()) reason = "asked for (--jacobian fd)";
  // The modes as the signals choose them at the point, then frozen.
  model.set_zero_crossing_detection(false);
  std::vector<double> dx(static_cast<size_t>(model.num_states()));
  derivatives_at(model, t, x, dx);
  model.set_zero_crossing_detection(true);
  Eigen::MatrixXd jac;
  if (reason.empty()) {
    method = "analytic";
    jac = analytic(model, t, x);
  } else {
    method = "central differences";
    jac = central_differences(model, t, x);
  }
  model.set_zero_crossing_detection(false);
  return jac;
}

LinearModel linearize(Diagram diagram, const OperatingPoint& op, const LinearizeOptions& options) {
  const AnalysisPoints& points = options.points;
  if (points.openings.empty() && (points.inputs.empty() || points.outputs.empty()))
    throw InputError("a linearisation needs an --input and an --output, or an --open loop");
  InstrumentedDiagram inst = instrument(std::move(diagram), points);
  auto model = compile(std::move(inst.diagram));
  std::vector<double> x = state_vector(*model, op);
  close_openings(*model, op.time, inst.inputs, x);
  LinearModel lin;
  const Eigen::MatrixXd jac = model_jacobian(*model, op.time, x, options.jacobian, lin.method, lin.method_reason);

  std::vector<int> plant, in, out;
  for (const auto& p : inst.inputs) in.push_back(state_index(*model, p.state));
  for (const auto& p : inst.outputs) out.push_back(state_index(*model, p.state));
  const std::vector<std::string> units = state_units(*model);
  for (int i = 0; i < model->num_states(); ++i)
    if (std::find(in.begin(), in.end(), i) == in.end() && std::find(out.begin(), out.end(), i) == out.end()) {
      plant.push_back(i);
      lin.states.push_back({model->state_names()[i], units[i]});
    }
  for (const auto& p : inst.inputs) lin.inputs.push_back({p.name, p.unit});
  for (const auto& p : inst.outputs) lin.outputs.push_back({p.name, p.unit});
  lin.A = jac(plant, plant);
  lin.B = jac(plant, in);
  lin.C = jac(out, plant);
  lin.D = jac(out, in);
  if (inst.loop_transfer) {
    lin.C = -lin.C;
    lin.D = -lin.D;
  }
  lin.time = op.time;
  lin.loop_transfer = inst.loop_transfer;
  for (const BlockInstance& b : model->diagram().blocks())
    if (const auto* h = dynamic_cast<const HistoryBlock*>(b.block.get()); h && !h->histories().empty())
      lin.constant_history_blocks.push_back(b.path);
  return lin;
}

}  // namespace blocksim::analysis
