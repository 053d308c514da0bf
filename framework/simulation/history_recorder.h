// Keeps the signal histories of one run (Block::declare_history): samples the
// declared ports from the solver's dense output after every accepted step, and at
// every event instant, into a HistoryStore the blocks read through their Contexts.
// The Simulator owns one when some block declares a history; it is its only hook
// into the stepping (framework/simulation/simulator.h).
//
// The step a solver tries may not read the step itself, which is not yet accepted:
// a delay of at least min_delay caps the step at the smallest such delay (the
// back-end's max_step; RK4's fixed step must not be longer, or the run is refused);
// a shorter delay (a VariableTransportDelay near 0) reads the last accepted step's
// polynomial, extrapolated over at most one step. IDA does not report its steps, so
// a diagram that needs it (algebraic loops) or chooses it cannot have histories:
// refused too, saying which.
#pragma once

#include <memory>
#include <vector>

#include "framework/history_block.h"
#include "framework/model/compiled_model.h"
#include "framework/simulation/history_store.h"
#include "framework/solvers/solver.h"
#include "framework/solvers/step_observer.h"

namespace blocksim {

class HistoryRecorder final : public StepObserver {
 public:
  // The model's discontinuities in (t0, t_end) (CompiledModel::discontinuities) and,
  // for every constant delay tau (min_delay = max_delay > 0), each of them moved
  // k tau later, k = 1..kDelayedCopies: where a delayed edge arrives (and, in a
  // delay loop, where its echoes do). Sorted, merged to the run's resolution.
  static std::vector<double> stops(const CompiledModel& model, double t0, double t_end);
  static constexpr int kDelayedCopies = 5;
  // True when some block of the model declared a history.
  static bool needed(const CompiledModel& model);
  // `eps`: the run's time resolution. The model's blocks read the store from now on.
  HistoryRecorder(CompiledModel& model, double eps);
  ~HistoryRecorder() override;
  HistoryRecorder(const HistoryRecorder&) = delete;
  HistoryRecorder& operator=(const HistoryRecorder&) = delete;

  // `options` with the step capped at the smallest declared min_delay. Throws
  // InputError, naming the block, where the solver cannot serve the histories.
  SolverOptions capped(SolverOptions options, SolverMethod method) const;
  // The segment being integrated ends at t_stop: samples there read the left limit.
  void segment_ends_at(double t_stop) { t_stop_ = t_stop; }
  void step_accepted(double t_start, double t_end, const DenseOutput& dense) override;
  // A model without states has no solver steps: its advance from t_from to t_to is
  // recorded as steps of its own, none longer than the smallest min_delay (so its
  // major steps are the output times, the stops and those). Nothing for a model with states.
  void advanced_without_states(double t_from, double t_to);
  // Before an event instant at t: forget what the solver stepped past it (the last
  // step, when t cuts it, is sampled again up to t from its interpolant, still valid).
  void instant_starts(double t);
  // After it: the values just after the instant (outputs computed at (t, x)).
  void instant_ends(double t, const double* x);

  const HistoryStore& store() const { return store_; }

 private:
  // One declared history: its block, its declaration, where its port's value is
  // after compute_outputs, its width.
  struct Signal {
    int block = 0;
    const HistoryDecl* decl = nullptr;
    const double* value = nullptr;
    int width = 0;
  };
  static std::vector<Signal> signals_of(const CompiledModel& model);
  static std::vector<HistoryStore::Spec> specs_of(const CompiledModel& model, const std::vector<Signal>& signals);
  void attach(const SignalHistory* store) const;
  // The outputs memo forgets its point: what the blocks read of the past changed.
  void history_changed();
  void append_all(double t, bool step_end);
  // The block that declared the smallest positive min_delay, and that delay.
  int shortest_delay_block(double& delay) const;

  CompiledModel& model_;
  std::vector<Signal> signals_;
  HistoryStore store_;
  std::vector<double> x_;
  double t_stop_ = 0;
  // The last step reported, while its interpolant is valid (until the next instant).
  const DenseOutput* last_dense_ = nullptr;
  double last_start_ = 0, last_end_ = 0;
};

}  // namespace blocksim
