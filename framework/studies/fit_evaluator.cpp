#include "framework/studies/fit_evaluator.h"

#include <algorithm>

#include "framework/interrupt.h"
#include "framework/studies/batch.h"

namespace blocksim {

FitEvaluator::FitEvaluator(const std::vector<FitExperiment>& experiments, std::vector<std::string> names,
                           const FitOptions& options, int budget)
    : experiments_(experiments), names_(std::move(names)), options_(options), budget_(budget) {
  for (const auto& x : experiments_) count_ += blocksim::residual_count(x);
}

std::vector<const PointResiduals*> FitEvaluator::evaluate(const std::vector<std::vector<double>>& points,
                                                          const std::string& stage) {
  std::vector<std::vector<double>> fresh;
  for (const auto& p : points)
    if (!record_.count(p) && std::find(fresh.begin(), fresh.end(), p) == fresh.end()) fresh.push_back(p);
  // An interrupt request stops the fit at the next evaluation; a batch it cut short
  // (its runs stop at their next step) is not recorded.
  if (!fresh.empty()) throw_if_interrupted("fit interrupted");
  const size_t per_point = experiments_.size();
  std::vector<ExperimentResiduals> runs(fresh.size() * per_point);
  parallel_for(runs.size(), options_.jobs, [&](size_t k) {
    runs[k] = evaluate_fit_experiment(experiments_[k % per_point], names_, fresh[k / per_point],
                                      options_.failure_residual);
  });
  if (!fresh.empty()) throw_if_interrupted("fit interrupted");
  for (size_t i = 0; i < fresh.size(); ++i) {
    PointResiduals p;
    p.ok = true;
    for (size_t e = 0; e < per_point; ++e) {
      ExperimentResiduals& run = runs[i * per_point + e];
      p.ok = p.ok && run.ok;
      p.residuals.insert(p.residuals.end(), run.values.begin(), run.values.end());
      p.experiments.push_back(std::move(run));
    }
    for (double r : p.residuals) p.cost += r * r;
    report(fresh[i], record_.emplace(fresh[i], std::move(p)).first->second, stage);
  }
  std::vector<const PointResiduals*> out;
  for (const auto& p : points) out.push_back(&record_.at(p));
  return out;
}

void FitEvaluator::report(const std::vector<double>& x, const PointResiduals& p, const std::string& stage) {
  ++evaluations_;
  if (!p.ok) ++failed_;
  // A feasible point beats every failed one; among equals the lower cost wins.
  if (best_x_.empty() || (p.ok && !best_ok_) || (p.ok == best_ok_ && p.cost < best_cost_)) {
    best_x_ = x;
    best_cost_ = p.cost;
    best_ok_ = p.ok;
  }
  if (!options_.progress) return;
  FitProgress progress;
  progress.evaluation = evaluations_;
  progress.budget = std::max(budget_, evaluations_);
  progress.stage = stage;
  progress.x = x;
  progress.cost = p.cost;
  progress.ok = p.ok;
  for (const auto& e : p.experiments)
    if (!e.ok) {
      progress.error = e.error;
      break;
    }
  progress.best_x = best_x_;
  progress.best_cost = best_cost_;
  options_.progress(progress);
}

}  // namespace blocksim
