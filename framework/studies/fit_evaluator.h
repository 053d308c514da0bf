// The residuals of every experiment of a fit at a batch of points, run in parallel
// (every (point, experiment) pair its own model instance, on `jobs` threads), and
// the record of the points run: a point asked for again is answered from it, and it
// keeps the best point seen. Progress is reported point by point in the order asked,
// after the batch, so it reads the same whatever the number of threads.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "framework/studies/fit.h"

namespace blocksim {

struct PointResiduals {
  std::vector<double> residuals;  // every experiment's, in order
  std::vector<ExperimentResiduals> experiments;
  double cost = 0;  // sum of squares
  bool ok = false;  // every experiment ran
};

class FitEvaluator {
 public:
  FitEvaluator(const std::vector<FitExperiment>& experiments, std::vector<std::string> names,
               const FitOptions& options, int budget);

  // The residuals at each point, evaluated in parallel where not recorded yet;
  // Interrupted, recording nothing, when a stop is requested before or during the runs.
  std::vector<const PointResiduals*> evaluate(const std::vector<std::vector<double>>& points,
                                              const std::string& stage);
  const PointResiduals& at(const std::vector<double>& point, const std::string& stage) {
    return *evaluate({point}, stage).front();
  }
  size_t residual_count() const { return count_; }
  int evaluations() const { return evaluations_; }
  int failed() const { return failed_; }
  const std::vector<double>& best() const { return best_x_; }

 private:
  void report(const std::vector<double>& x, const PointResiduals& p, const std::string& stage);

  const std::vector<FitExperiment>& experiments_;
  std::vector<std::string> names_;
  const FitOptions& options_;
  int budget_;
  size_t count_ = 0;
  std::map<std::vector<double>, PointResiduals> record_;
  int evaluations_ = 0, failed_ = 0;
  std::vector<double> best_x_;
  double best_cost_ = 0;
  bool best_ok_ = false;
};

}  // namespace blocksim
