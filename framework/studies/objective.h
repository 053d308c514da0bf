// Objectives for tuning: a number from one run (ISE, IAE, ITAE or RMSE of a logged
// error signal, or a step-specification penalty), and the objective over several
// experiments (diagrams and parameter sets) combined into one value, the
// experiments run in parallel.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/studies/diagram_template.h"
#include "framework/simulation/simulation.h"

namespace blocksim {

enum class ObjectiveKind { Ise, Iae, Itae, Rmse, StepSpec };

// "ise", "iae", "itae", "rmse", "step-spec"; InputError naming them otherwise.
ObjectiveKind parse_objective_kind(const std::string& text);
const char* to_string(ObjectiveKind kind);

// Limits of the step-spec penalty. The penalty is the sum over the three figures of
// max(0, figure/limit - 1): zero when every limit is met, growing with the relative
// excess. A response that never settles counts with a settling time of twice the
// record length, one that never reaches 90 % of the step with 100 % overshoot
// excess on top.
struct StepSpecLimits {
  double overshoot_percent = 10.0;   // [%]
  double settling_time = 2.0;        // [s], 2 % band
  double steady_state_error = 1e-3;  // [units of the signal], mean over the last 1 s
};

struct ObjectiveSpec {
  ObjectiveKind kind = ObjectiveKind::Itae;
  std::string error = "e";                         // logged error column (ISE, IAE, ITAE, RMSE)
  std::string signal = "x", reference = "x_ref";  // step-spec: response and set point
  StepSpecLimits limits;
};

// The logged columns the objective reads.
std::vector<std::string> objective_columns(const ObjectiveSpec& spec);

// The objective of one finished run. Throws InputError when a column is missing and
// std::invalid_argument for unusable samples (fewer than two rows).
double objective_value(const ObjectiveSpec& spec, const SimulationResult& result);

// One experiment of a tuning objective: a diagram with its own overrides and
// simulation settings, its objective and its weight in the combination.
struct Experiment {
  std::string label;
  std::shared_ptr<const DiagramTemplate> diagram;
  Overrides overrides;
  SimulationOverrides simulation;
  ObjectiveSpec objective;
  double weight = 1.0;
};

enum class Combine { Sum, Max };  // weighted sum, or the worst weighted experiment

struct ExperimentScore {
  double value = 0;  // unweighted objective; meaningless when !ok
  bool ok = false;
  std::string error;  // why not: the solver's failure or the bad input
};

struct Score {
  double total = 0;  // combined weighted value over the experiments; meaningless when !feasible
  bool feasible = false;  // every experiment ran to the end
  std::vector<ExperimentScore> experiments;
};

// The tuning objective: parameters `names` take the values given to evaluate(), as
// overrides after each experiment's own; experiments run on `jobs` threads.
class ExperimentObjective {
 public:
  ExperimentObjective(std::vector<Experiment> experiments, std::vector<std::string> names, Combine combine,
                      int jobs);
  // Never throws for a failing run: a solver failure or a value some block rejects
  // makes the score infeasible and says why.
  Score evaluate(const std::vector<double>& values) const;
  // The two halves of evaluate(), for evaluations spread over processes: experiment
  // i alone at `values`, and the score of every experiment's result.
  ExperimentScore evaluate_experiment(size_t i, const std::vector<double>& values) const;
  Score combine(std::vector<ExperimentScore> scores) const;
  const std::vector<Experiment>& experiments() const { return experiments_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<Experiment> experiments_;
  std::vector<std::string> names_;
  Combine combine_;
  int jobs_;
};

}  // namespace blocksim
