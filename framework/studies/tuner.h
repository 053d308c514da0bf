// Bounded derivative-free minimisation with NLopt, for tuning diagram parameters:
// an optional global first stage (DIRECT-L or CRS2) over the whole box, then a local
// method (BOBYQA by default, or Sbplx, Nelder-Mead, COBYLA) from the best point found.
//
// The search runs in the unit box (each parameter scaled to [0, 1] by its bounds),
// so parameters of different magnitudes (Kp in hundreds, Kd in tens) weigh the same
// and tolerances are fractions of each range. The start point is evaluated first and
// is the reference of the result.
//
// An infeasible point (a simulation that failed) must not stop the search nor wreck
// the local method's model: it scores 10 times the worst feasible value seen so far
// (1e6 before any), which is finite, deterministic and worse than every feasible point.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace blocksim {

struct TunedParameter {
  std::string name;
  double lower = 0, upper = 1;
  double start = 0;  // within [lower, upper]
};

// "lower" or "upper" when `value` finished on that bound of p's range, or within
// kBoundTolerance of the range's width of it: the optimum may lie outside the range,
// which a user should widen; nullptr when inside.
constexpr double kBoundTolerance = 1e-3;
const char* bound_reached(const TunedParameter& p, double value);

struct TunerProgress {
  int evaluation = 0;  // 1-based count of objective evaluations so far
  int max_evals = 0;
  std::string stage;   // "start", "global direct", "local bobyqa"
  std::vector<double> x;
  double value = 0;
  bool feasible = false;
  std::vector<double> best_x;
  double best_value = 0;  // best feasible so far (the start's when none is feasible yet)
  bool best_feasible = false;
};

struct TunerOptions {
  std::string local = "bobyqa";  // bobyqa | sbplx | neldermead | cobyla
  std::string global;            // "" (none) | direct | crs2
  int max_evals = 150;           // every evaluation, the start's included
  int global_evals = 0;          // of max_evals, for the global stage; 0: half
  double xtol = 1e-4;            // stop when steps are below this fraction of each range
  double ftol_rel = 1e-8;        // or the objective changes less than this, relatively
  unsigned long seed = 1;        // CRS2 is randomised; a fixed seed makes it repeatable
  std::function<void(const TunerProgress&)> progress;  // after every evaluation
};

struct TuneResult {
  std::vector<double> best;  // parameter values
  double best_value = 0;
  bool feasible = false;     // best is a feasible point
  std::vector<double> start;
  double start_value = 0;
  bool start_feasible = false;
  int evaluations = 0;
  int infeasible = 0;        // evaluations that failed
  std::string stop_reason;   // NLopt's, in words
  // The signal of an interrupt request (framework/interrupt.h) that stopped the
  // search; best is then the best of the evaluations finished before it (the one
  // under way when it came is left out: its runs were cut short).
  int interrupted = 0;
};

// What the tuner minimises: the value at x and whether x is feasible (the value is
// ignored when not). It may throw only for errors that should end the run, and
// Interrupted (framework/interrupt.h) when a stop was requested before x was
// evaluated: the search then ends with the best point so far (TuneResult::interrupted).
using TunerObjective = std::function<std::pair<double, bool>(const std::vector<double>& x)>;

// Throws InputError for an unknown algorithm, empty or inverted bounds, a start
// outside them, or max_evals < 2. NLopt is the module "nlopt" (framework/studies/nlopt/,
// framework/module.h), loaded at the first call; ModuleUnavailable when it cannot be.
TuneResult minimize(const std::vector<TunedParameter>& parameters, const TunerObjective& objective,
                    const TunerOptions& options);

// The module's table: minimize() itself.
struct TunerModule {
  TuneResult (*minimize)(const std::vector<TunedParameter>& parameters, const TunerObjective& objective,
                         const TunerOptions& options);
};

// Names accepted by TunerOptions::local and ::global, for help texts.
const std::vector<std::string>& local_algorithms();
const std::vector<std::string>& global_algorithms();

}  // namespace blocksim
