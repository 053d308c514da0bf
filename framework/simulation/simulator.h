// The simulation loop of a compiled model, as a class: initialise, advance to a
// time, process an event instant.
#pragma once

#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/simulation/history_recorder.h"
#include "framework/simulation/model_dae.h"
#include "framework/simulation/model_ode.h"
#include "framework/simulation/options.h"
#include "framework/simulation/result.h"
#include "framework/simulation/row_sink.h"
#include "framework/simulation/sample_clock.h"
#include "framework/solvers/solver.h"

namespace blocksim {

// Advances one compiled model through time from its initial states, with one
// solver (CVODE, RK4, or IDA for a model with algebraic loops), and records the
// logged signals at the output times. The model's blocks and layout are const; the
// simulator changes only the model's workspace and its own state vector, and
// leaves the workspace as a new one is (detection off, no hits, no crossings) when
// it is destroyed.
//
// Time is cut into smooth segments. Their ends ("stops") are the sources'
// discontinuities, the sample hits of every discrete rate, t_end, and the zero
// crossings the solver locates inside a segment. The solver never integrates
// across a stop; it is restarted after each, so no step straddles a jump.
//
//   initialize():
//     x = initial states at t0 (initialise hooks, loops solved, modes and
//         discrete states at their declared values), then the options' initial
//         values by state name over them
//     process_instant(t0)
//     restart the solver at (t0, x)
//   advance_to(t_out):
//     while t < t_out:
//       target = min(t_out, next stop)
//       integrate to target (the solver may step past it and interpolate back,
//                            never past the stop)
//       if the solver located a crossing at t_root < target:
//         t = t_root; process_instant(t); restart; continue
//       t = target
//       if target is a stop: process_instant(t); restart unless t = t_end
//   run():
//     initialize()
//     for each output time t_out:
//       advance_to(t_out); record the row at t_out
//       if the segment started with a surface at exactly zero and some mode is
//         now behind its signal (a crossing from that zero the solver could not
//         see): process_instant(t_out); restart
//
//   process_instant(t), in this order:
//     1. the surfaces just before t, when a stop may have jumped them
//     2. the discrete rates with a hit at t: their blocks run at this instant
//     3. settle: every output, then the modes, again until no mode changes
//        (at most 50 sweeps, then a warning)
//     4. crossings: those the solver located, or the surfaces that changed sign
//        across a jump (step 1 against now), in their declared directions; each
//        is logged as an event and counted for the chattering guard, then its
//        block's on_crossing may reset states, and the modes settle again
//     5. surfaces exactly zero now: the side they leave to, probed a short step
//        ahead, decides the modes (the solver could not report them leaving zero)
//     5b. conditional subsystems: a level change fires a triggered one for this
//        instant, wakes or puts to sleep an enabled one (states or outputs reset as
//        configured); then the outputs settle again (framework/model/conditional_layout.h)
//     6. the discrete blocks at a hit update their states
//     7. every output at t from the values just after the instant
//
// An output time that falls on an instant therefore records the right limit: the
// values just after the instant. The chattering guard suspends the detection of a
// block whose crossings come max_consecutive_crossings times in a row, each within
// chatter_interval of the previous one; its modes then follow its signals.
//
// Signal histories (a model with TransportDelay, Memory, Backlash...): the
// HistoryRecorder (framework/simulation/history_recorder.h) sees every step the
// solver accepts and samples the declared ports from its interpolant; process_instant
// first drops what the solver stepped past t and at its end records the values just
// after it. The stops include the sources' edges moved by each constant delay, and the
// solver's step is capped at the shortest one.
//
// Rows go to the sinks given (framework/simulation/row_sink.h) through a bounded
// buffer; without sinks they are kept in the result.
//
// Solver failures do not throw from run(): the result keeps the rows up to the
// failure and says why. An interrupt request (framework/interrupt.h) stops the run
// at the solver's next step: the rows up to then are kept and the result says which
// signal stopped it. Bad options throw InputError from the constructor.
class Simulator {
 public:
  Simulator(CompiledModel& model, const SimulationOptions& options, std::vector<RowSink*> sinks = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Initial states, the instant at t0, the solver restarted there. Throws SolverError.
  void initialize();
  // Integrates to t_out (> time()), processing every instant up to and at it. Throws
  // SolverError.
  void advance_to(double t_out);
  // initialize(), advance_to() and a row at every output time; the result.
  SimulationResult run();

  // Sees every row run() records, as it records it (time first, then the logged
  // columns in the result's order); returning false stops the run after that row,
  // and stopped() then says so. `blocksim serve` streams its runs through it.
  using RowObserver = std::function<bool(std::span<const double> row)>;
  void observe_rows(RowObserver observer) { observer_ = std::move(observer); }
  bool stopped() const { return stopped_; }

  double time() const { return t_; }
  const std::vector<double>& state() const { return x_; }
  // The signal histories of this run (null when no block declared one).
  const HistoryStore* history() const { return history_ ? &history_->store() : nullptr; }

 private:
  void process_instant(double t, bool root, bool first);
  void refuse_conditionals(const CompiledModel& model, const SimulationOptions& o);
  void take_hits(double t);
  void take_roots();
  void crossings_across(double t);
  void settle(double t);
  bool log_crossings(double t);
  void count_crossing(int block, double t);
  void resolve_zero_surfaces(double t);
  void repair_modes(double t_out);
  double next_stop() const;
  void record(double t);
  void record_rows();
  // Hands the row just recorded to the observer; false when it asked to stop.
  bool row_accepted();
  void fail(const SolverError& e);
  std::unique_ptr<Solver> make_solver_for(const SolverOptions& requested);
  static std::string non_finite_message(const NonFinite& nf);
  // The output times of o, after the checks that need the model: the sample rates'
  // hits and, when the rows are kept, the result's memory (framework/simulation/validate.h).
  static OutputGrid checked_output_times(const CompiledModel& model, const SimulationOptions& o, bool keep_rows);
  std::vector<RowSink*> sinks_or_result(std::vector<RowSink*> sinks, SimulationResult& result);
  static constexpr int kMaxSweeps = 50;  // of settle_instant, per settle

  CompiledModel& model_;
  const SimulationOptions& o_;
  SimulationResult r_;
  std::unique_ptr<ResultSink> keep_;  // when no sink was given
  const OutputGrid times_;
  size_t width_ = 0;  // of a row
  RowBuffer rows_;
  ModelOde ode_;
  ModelDae dae_;  // a model with algebraic loops runs on IDA, as the DAE of its states and loop unknowns
  std::unique_ptr<HistoryRecorder> history_;  // when some block declared a history
  std::unique_ptr<Solver> solver_;
  const std::vector<double> discontinuities_;
  const double eps_;
  SampleClock clock_;
  size_t next_discontinuity_ = 0;
  const int nz_;
  bool detect_ = false;  // the solver locates crossings
  std::vector<double> g_before_, g_after_, g_probe_, x_probe_, dx_probe_;
  std::vector<int> directions_;
  std::vector<char> hits_;
  struct Chatter {
    double last = -std::numeric_limits<double>::infinity();
    int count = 0;
  };
  std::vector<Chatter> chatter_;  // per block
  bool warned_unsettled_ = false;
  bool zero_at_restart_ = false;  // some surface was exactly zero at the last instant
  std::vector<double> x_;
  double t_ = 0, stop_ = 0;
  RowObserver observer_;
  bool stopped_ = false;
  const double* last_row_ = nullptr;  // the row record() wrote last
  std::chrono::steady_clock::time_point start_;
};

}  // namespace blocksim
