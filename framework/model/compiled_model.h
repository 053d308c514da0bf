// The executable form of a diagram: execution order, one contiguous signal buffer,
// one state vector layout. Evaluating it allocates nothing and looks nothing up by
// name; per-block pointer tables are built once, at compile time.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/model/diagram.h"
#include "framework/model/hybrid_layout.h"

namespace blocksim {

// Where a non-finite value appeared, for the solver's error message.
struct NonFinite {
  double time = 0;
  std::string what;  // "output 'plant/valve.Av'" or "derivative of state 'plant/piston.v'"
  double value = 0;
};

// One strong component of the direct-feedthrough graph.
struct AlgebraicLoop {
  std::vector<std::string> ports;    // "block.port" of every output in the loop
  std::vector<std::string> tearing;  // the torn outputs (framework/model/tearing.h)
  int unknowns = 0;                  // their total width: IDA's algebraic unknowns
  SourceLocation where;              // a block of the loop, for messages
  // "algebraic loop through s.y, g1.y, g2.y (tearing s.y)"
  std::string describe() const;
};

class CompiledModel {
 public:
  CompiledModel(const CompiledModel&) = delete;
  CompiledModel& operator=(const CompiledModel&) = delete;

  int num_states() const { return static_cast<int>(state_names_.size()); }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<double>& state_nominals() const { return state_nominal_; }
  const std::vector<std::string>& execution_order() const { return order_names_; }
  const Diagram& diagram() const { return diagram_; }
  int num_blocks() const { return static_cast<int>(diagram_.blocks().size()); }

  // Initial states at t0: declared values, then each block's `initialize` hook with
  // its inputs computed (twice over, so chains of initialising blocks settle). Also
  // resets the modes and discrete states to their declared values first, and
  // evaluates every discrete block once (its outputs before its first hit).
  // `solve_loops` false: the algebraic loops keep their guesses (for `check`, which
  // reports the model without solving it; the Newton solve is dense in the unknowns).
  std::vector<double> initial_states(double t0, bool solve_loops = true);

  // Computes every output at (t, x). Returns false when a value is not finite and
  // keeps the first such one in `non_finite()`.
  bool compute_outputs(double t, const double* x);
  // Outputs, then dx/dt. Returns false on a non-finite output or derivative.
  bool compute_derivatives(double t, const double* x, double* dx);
  const std::optional<NonFinite>& non_finite() const { return non_finite_; }
  void clear_non_finite() { non_finite_.reset(); }

  // Times in (t0, t_end) where some source jumps or kinks, sorted, unique.
  std::vector<double> discontinuities(double t0, double t_end) const;

  // Signal value of an output port after compute_outputs.
  const double* signal(PortRef output) const;
  int signal_width(PortRef output) const;

  // --- Events and discrete time (framework/model/compiled_model_hybrid.cpp) ---
  // Surface elements: owner block (diagram index), "name" or "name[i]", and the
  // declared direction (+1 rising only, -1 falling only, 0 either).
  int num_zero_crossings() const { return static_cast<int>(hybrid_.zc.size()); }
  int zero_crossing_block(int i) const { return hybrid_.zc_block[i]; }
  const std::string& zero_crossing_name(int i) const { return hybrid_.zc_name[i]; }
  const std::vector<int>& zero_crossing_directions() const { return hybrid_.zc_direction; }
  const std::string& block_path(int block) const { return diagram_.blocks()[block].path; }
  const std::vector<SampleRate>& sample_rates() const { return hybrid_.rates; }
  // Outputs at (t, x), then every surface into g (num_zero_crossings() values); the
  // surfaces of a block whose detection is suspended read 1, so they never cross.
  bool compute_zero_crossings(double t, const double* x, double* g);
  // The next output time: surfaces evaluated there compute every output, which the
  // row recorded there then reuses (CVODE evaluates the surfaces at each output time
  // before it returns). Elsewhere they compute only what they read.
  void expect_output_at(double t) { full_outputs_at_ = t; }
  // Detection on (simulate() sets it): modes change only at event instants. Off (the
  // default, and what simulate() leaves), and for a suspended block, modes follow the
  // signals at every evaluation.
  void set_zero_crossing_detection(bool on);
  void suspend_zero_crossings(int block);
  // The discrete blocks that run at the next instant: those of the rates flagged in
  // `hit` (one flag per sample_rates() entry).
  void set_hits(const std::vector<char>& hit);
  void clear_hits();
  // Directions of the crossings at this instant, one per surface element (c.crossed()).
  void set_crossings(const std::vector<int>& directions);
  void clear_crossings();
  // At an event instant: outputs (the discrete blocks at a hit included) and modes,
  // again until no mode changes, at most `max_sweeps` times; false if they never settle.
  bool settle_instant(double t, const double* x, int max_sweeps);
  // Each block with a crossing now runs on_crossing, which may reset its states in x.
  // True if x changed.
  bool apply_crossings(double t, double* x);
  // `update` of the discrete blocks at a hit; their next states become current.
  void update_discrete(double t, const double* x);
  // True when some block, asked now (outputs computed at (t, x)), would choose other
  // modes than it has: a crossing the solver did not report (a surface that was
  // exactly zero at a restart and then turned back). The modes are left as they were.
  bool modes_stale(double t, const double* x);

  // Logged columns (expanded: a width-3 signal gives name[1..3]) and their values.
  const std::vector<std::string>& log_columns() const { return log_columns_; }
  const std::vector<std::string>& log_units() const { return log_units_; }  // per column
  void read_logs(double* row) const;

  // Algebraic loops (framework/model/compiled_model_loops.cpp). Each is torn: the
  // consumers of a torn signal read a guess slot, one unknown z per element, and
  // compute_outputs uses the unknowns as they are. IDA solves g(t, x, z) = z.
  const std::vector<AlgebraicLoop>& algebraic_loops() const { return loops_.loops; }
  int num_algebraic() const { return static_cast<int>(loops_.guess.size()); }
  const std::vector<std::string>& algebraic_names() const { return loops_.names; }  // "s.y", "v.y[2]"
  int loop_of_algebraic(int k) const { return loops_.loop_of[k]; }
  void get_algebraic(double* z) const;
  void set_algebraic(const double* z);
  // The DAE residual, allocation-free: sets the unknowns to z, computes every output
  // and dx = f(t, x, z), and rz = g(t, x, z) - z (computed torn signals minus z).
  // Returns false on a non-finite value, as compute_derivatives.
  bool compute_residual(double t, const double* x, const double* z, double* dx, double* rz);
  // Solves the loops at (t, x) for the unknowns by damped Newton, starting from their
  // current values, and leaves the outputs computed at the result. Returns false when
  // it does not converge; the unknowns are then the best point found (never worse
  // than the start).
  bool settle_loops(double t, const double* x);

 private:
  friend std::unique_ptr<CompiledModel> compile(Diagram diagram);
  friend class AnalyticJacobian;  // reads the layout to propagate sensitivities
  explicit CompiledModel(Diagram diagram) : diagram_(std::move(diagram)) {}

  struct Slot {
    const Block* block = nullptr;
    int in_first = 0;
    int out_first = 0;
    int x_offset = 0;
  };
  Context context(const Slot& s, double t, const double* x, double* dx,
                  double* x_mut = nullptr, Access access = Access::None) const {
    return Context(t, in_ptr_.data() + s.in_first, in_width_.data() + s.in_first,
                   out_ptr_.data() + s.out_first, out_width_.data() + s.out_first,
                   x + s.x_offset, dx ? dx + s.x_offset : nullptr,
                   x_mut ? x_mut + s.x_offset : nullptr,
                   hybrid_.view_of[static_cast<size_t>(&s - slots_.data())], access);
  }
  bool check_outputs(double t);
  // Invalidates the outputs memo: anything but (t, x) that outputs depend on changed
  // (modes, hits, crossings, discrete states, detection).
  void forget_outputs() { memo_.valid = false; }
  // True when every output was last computed at (t, x) and nothing else changed since.
  bool outputs_memo_holds(double t, const double* x) const {
    return memo_.valid && t == memo_.t && std::equal(x, x + memo_.x.size(), memo_.x.data());
  }
  // Evaluates the blocks of `order` (skipping discrete blocks not at a hit).
  void evaluate_outputs(double t, const double* x, const std::vector<int>& order);
  // One update_modes over every block with modes; true if some mode changed.
  bool update_modes(double t, const double* x);
  // Lays out modes, surfaces, discrete states and rates (after slots, widths and the
  // outputs order); checks the rate transitions. InputError naming the block otherwise.
  void link_hybrid(std::vector<int> input_source);
  int diagram_block_of_output(int global_output) const;
  PortRef output_port_of(int global_output) const;

  Diagram diagram_;
  std::vector<Slot> slots_;           // one per block, diagram order
  std::vector<int> output_order_;     // block evaluations for outputs, may repeat a block
  std::vector<int> state_blocks_;     // blocks with states
  std::vector<double> signals_;
  std::vector<const double*> in_ptr_;
  std::vector<int> in_width_;
  std::vector<double*> out_ptr_;
  std::vector<int> out_width_;
  std::vector<int> out_offset_;       // per global output: offset in signals_
  std::vector<int> out_global_first_; // per block: index of its first output in out_*
  std::vector<std::string> signal_names_;  // per signal element, for messages
  std::vector<std::string> state_names_;
  std::vector<double> state_nominal_;
  std::vector<double> state_initial_;
  std::vector<std::string> order_names_;
  std::vector<std::string> log_columns_;
  std::vector<std::string> log_units_;
  std::vector<int> log_offsets_;      // per log column: offset into signals_
  std::optional<NonFinite> non_finite_;
  // The point (t, x) at which compute_outputs last computed every output, all finite,
  // with the modes, hits and discrete states as they still are: compute_outputs
  // there again returns at once. With zero crossings, CVODE evaluates the surfaces
  // (so every output) at each output time before returning to simulate(), which then
  // records the row at the same point: without the memo every row cost two full
  // evaluations. Off while modes follow their signals (an evaluation may change them)
  // and with algebraic loops (the unknowns live in the signal buffer).
  struct OutputsMemo {
    bool valid = false;
    double t = 0;
    std::vector<double> x;  // sized at compile time
  };
  OutputsMemo memo_;
  double full_outputs_at_ = std::numeric_limits<double>::quiet_NaN();  // expect_output_at
  struct Loops {
    std::vector<AlgebraicLoop> loops;
    std::vector<int> computed;  // per unknown: offset of the torn signal element in signals_
    std::vector<int> guess;     // per unknown: offset of its guess slot in signals_
    std::vector<std::string> names;
    std::vector<int> loop_of;
    std::vector<double> scratch;  // settle_loops: n * (n + 6), sized at compile time
  };
  Loops loops_;
  HybridLayout hybrid_;  // modes, surfaces, discrete states (framework/model/compiled_model_hybrid.cpp)
};

// The most algebraic-loop unknowns a model may have: the loops' Newton solve
// (settle_loops) holds a dense n x n Jacobian, 200 MB at this size.
inline constexpr int kMaxLoopUnknowns = 5000;

// Checks and compiles a diagram; throws InputError naming the block and port for an
// unconnected or doubly connected input or a width mismatch. Algebraic loops are
// torn (framework/model/tearing.h); simulate() then solves the model with IDA.
std::unique_ptr<CompiledModel> compile(Diagram diagram);

// The strong components of the feedthrough graph that form loops, with the tearing
// compile() would choose.
std::vector<AlgebraicLoop> find_algebraic_loops(const Diagram& diagram);

}  // namespace blocksim
