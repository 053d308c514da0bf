#include "framework/analysis/trim.h"

#include <algorithm>
#include <cmath>

#include "framework/analysis/analysis_points.h"
#include "framework/analysis/linearizer.h"
#include "framework/error.h"
#include "framework/simulation/state_values.h"

namespace blocksim::analysis {

namespace {

int index_of(const std::vector<std::string>& names, const std::string& name, const std::string& what) {
  const int i = find_state(names, name);
  if (i < 0) throw InputError(what + ": no state '" + name + "'" + state_suggestions(names, name));
  return i;
}

// The problem in index form: which states are unknowns, which derivatives residuals.
struct Problem {
  CompiledModel& model;
  double t;
  std::vector<int> unknowns, rows;
  std::string jacobian;
  std::string method;

  // Scaled residual at x; false when the model is not finite there.
  bool residual(const std::vector<double>& x, Eigen::VectorXd& r) {
    std::vector<double> dx(x.size());
    model.clear_non_finite();
    if (!model.compute_derivatives(t, x.data(), dx.data())) return false;
    r.resize(static_cast<Eigen::Index>(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i) r[i] = dx[rows[i]] / model.state_nominals()[rows[i]];
    return r.allFinite();
  }
  Eigen::MatrixXd jacobian_at(const std::vector<double>& x) {
    std::string reason;
    Eigen::MatrixXd full = model_jacobian(model, t, x, jacobian, method, reason);
    Eigen::MatrixXd j = full(rows, unknowns);
    for (size_t i = 0; i < rows.size(); ++i) j.row(i) /= model.state_nominals()[rows[i]];
    return j;
  }
};

// Levenberg-Marquardt from x (see trim.h); returns the iterations taken.
int solve(Problem& p, std::vector<double>& x, double tolerance, int max_iterations, bool& converged) {
  Eigen::VectorXd r;
  if (!p.residual(x, r)) throw SolverError(p.t, "the model is not finite at the trim's start point");
  double mu = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    if (r.size() == 0 || r.cwiseAbs().maxCoeff() <= tolerance) {
      converged = true;
      return it;
    }
    const Eigen::MatrixXd j = p.jacobian_at(x);
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * r;
    // Marquardt's scaling, floored so a column with no influence stays put.
    const Eigen::VectorXd scale = jtj.diagonal().cwiseMax(1e-12 * std::max(1.0, jtj.diagonal().maxCoeff()));
    bool improved = false;
    for (int tries = 0; tries < 40 && !improved; ++tries) {
      Eigen::MatrixXd lhs = jtj;
      lhs.diagonal() += mu * scale;
      const Eigen::VectorXd step = lhs.ldlt().solve(-g);
      std::vector<double> trial = x;
      for (size_t k = 0; k < p.unknowns.size(); ++k) trial[p.unknowns[k]] += step[k];
      Eigen::VectorXd r_trial;
      if (p.residual(trial, r_trial) && r_trial.squaredNorm() < r.squaredNorm()) {
        x = std::move(trial);
        r = r_trial;
        mu = std::max(mu / 2, 1e-12);
        improved = true;
      } else {
        mu *= 4;
      }
    }
    if (!improved) break;  // no step lowers the residual: a local minimum
  }
  converged = r.size() == 0 || r.cwiseAbs().maxCoeff() <= tolerance;
  return max_iterations;
}

}  // namespace

TrimResult trim(Diagram diagram, const TrimSpec& spec) {
  AnalysisPoints points;
  points.inputs = spec.free_inputs;
  InstrumentedDiagram inst = instrument(std::move(diagram), points);
  auto model = compile(std::move(inst.diagram));
  const auto& names = model->state_names();
  std::vector<double> x = state_vector(*model, spec.start);
  apply_state_values(*model, spec.fixed, x);

  std::vector<char> is_input(names.size(), 0), is_fixed(names.size(), 0);
  for (const auto& p : inst.inputs) is_input[index_of(names, p.state, "--free")] = 1;
  for (const auto& f : spec.fixed) is_fixed[index_of(names, f.name, "--fix")] = 1;
  Problem problem{*model, spec.start.time, {}, {}, spec.jacobian, ""};
  for (size_t i = 0; i < names.size(); ++i) {
    if (!is_fixed[i]) problem.unknowns.push_back(static_cast<int>(i));
    if (!is_input[i] && spec.zero.empty()) problem.rows.push_back(static_cast<int>(i));
  }
  for (const auto& z : spec.zero) problem.rows.push_back(index_of(names, z, "--zero"));
  if (problem.unknowns.empty()) throw InputError("trim: every state is fixed; nothing to solve for");

  TrimResult result;
  result.iterations = solve(problem, x, spec.tolerance, spec.max_iterations, result.converged);
  result.method = problem.method.empty() ? "none needed" : problem.method;
  Eigen::VectorXd r;
  problem.residual(x, r);
  result.residual = r.size() ? r.cwiseAbs().maxCoeff() : 0;
  std::vector<double> dx(x.size());
  model->compute_derivatives(spec.start.time, x.data(), dx.data());
  for (int row : problem.rows) result.derivatives.emplace_back(names[row], dx[row]);
  for (size_t i = 0; i < names.size(); ++i)
    if (!is_input[i]) result.point.states.push_back({names[i], x[i], {}});
  for (size_t k = 0; k < inst.inputs.size(); ++k)
    result.inputs.emplace_back(spec.free_inputs[k], x[index_of(names, inst.inputs[k].state, "--free")]);
  result.point.time = spec.start.time;
  return result;
}

}  // namespace blocksim::analysis
