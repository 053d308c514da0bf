// The executable form of a diagram, in three parts: the description (the diagram's
// blocks, const: their parameters are baked in), the compiled layout
// (framework/model/model_layout.h: execution order, buffer offsets, immutable and
// shared by every run compiled from the same structure) and the workspace
// (framework/model/workspace.h: signals, modes, discrete states, memo; this run's
// own). Evaluating allocates nothing and looks nothing up by name; the per-block
// slots and pointer tables are built once, when the model is created.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/model/diagram.h"
#include "framework/model/model_layout.h"
#include "framework/model/workspace.h"

namespace blocksim {

class CompiledModel {
 public:
  CompiledModel(const CompiledModel&) = delete;
  CompiledModel& operator=(const CompiledModel&) = delete;

  int num_states() const { return L_->num_states; }
  const std::vector<std::string>& state_names() const { return L_->state_names; }
  const std::vector<double>& state_nominals() const { return start_.nominals; }
  const std::vector<std::string>& execution_order() const { return L_->order_names; }
  const Diagram& diagram() const { return diagram_; }
  int num_blocks() const { return static_cast<int>(diagram_.blocks().size()); }
  // The layout, to compile another diagram of the same structure without sorting
  // and laying it out again (compile(Diagram, layout)).
  const std::shared_ptr<const ModelLayout>& layout() const { return layout_; }
  const Workspace& workspace() const { return ws_; }

  // Initial states at t0: declared values, then each block's `initialize` hook with
  // its inputs computed (twice over, so chains of initialising blocks settle). Also
  // starts the workspace (modes and discrete states to their declared values, no
  // crossing, nothing suspended) and evaluates every discrete block once (its
  // outputs before its first hit).
  // `solve_loops` false: the algebraic loops keep their guesses (for `check`, which
  // reports the model without solving it; the Newton solve is dense in the unknowns).
  std::vector<double> initial_states(double t0, bool solve_loops = true);

  // Computes every output at (t, x). Returns false when a value is not finite and
  // keeps the first such one in `non_finite()`.
  bool compute_outputs(double t, const double* x);
  // Outputs, then dx/dt. Returns false on a non-finite derivative, and names the
  // non-finite output it came from if there is one (only the derivatives are scanned
  // while they are finite: an output that reaches no state is found by
  // compute_outputs or compute_zero_crossings, where it is read).
  bool compute_derivatives(double t, const double* x, double* dx);
  // The outputs a row at (t, x) reads: the logged signals and the surfaces' inputs,
  // with every block upstream of them (HybridLayout::row_order), not every output.
  // The other signals keep their last values; once one of those is not finite, rows
  // compute every output (until the next initial_states), so a non-finite output is
  // reported at the first row where it is. Returns false as compute_outputs.
  bool compute_row_outputs(double t, const double* x);
  const std::optional<NonFinite>& non_finite() const { return ws_.non_finite(); }
  void clear_non_finite() { ws_.clear_non_finite(); }

  // Times in (t0, t_end) where some source jumps or kinks, sorted, unique.
  std::vector<double> discontinuities(double t0, double t_end) const;

  // Signal value of an output port after compute_outputs.
  const double* signal(PortRef output) const;
  int signal_width(PortRef output) const;

  // --- Events and discrete time (framework/model/compiled_model_hybrid.cpp) ---
  // Surface elements: owner block (diagram index), "name" or "name[i]", and the
  // declared direction (+1 rising only, -1 falling only, 0 either).
  int num_zero_crossings() const { return L_->hybrid.num_zc; }
  int zero_crossing_block(int i) const { return L_->hybrid.zc_block[i]; }
  const std::string& zero_crossing_name(int i) const { return L_->hybrid.zc_name[i]; }
  const std::vector<int>& zero_crossing_directions() const { return L_->hybrid.zc_direction; }
  const std::string& block_path(int block) const { return diagram_.blocks()[block].path; }
  const std::vector<SampleRate>& sample_rates() const { return L_->hybrid.rates; }
  // Outputs at (t, x), then every surface into g (num_zero_crossings() values); the
  // surfaces of a block whose detection is suspended read 1, so they never cross.
  bool compute_zero_crossings(double t, const double* x, double* g);
  // The next output time: surfaces evaluated there compute the row's outputs, which
  // the row recorded there then reuses (CVODE evaluates the surfaces at each output time
  // before it returns). Elsewhere they compute only what they read.
  void expect_output_at(double t) { ws_.expect_output_at(t); }
  // Detection on (the Simulator sets it): modes change only at event instants. Off
  // (the default, and what a simulation leaves), and for a suspended block, modes
  // follow the signals at every evaluation.
  void set_zero_crossing_detection(bool on) { ws_.set_detection(on); }
  void suspend_zero_crossings(int block) { ws_.suspend(block); }
  // The discrete blocks that run at the next instant: those of the rates flagged in
  // `hit` (one flag per sample_rates() entry).
  void set_hits(const std::vector<char>& hit) { ws_.set_hits(hit); }
  void clear_hits() { ws_.clear_hits(); }
  // Directions of the crossings at this instant, one per surface element (c.crossed()).
  void set_crossings(const std::vector<int>& directions) { ws_.set_crossings(directions); }
  void clear_crossings() { ws_.clear_crossings(); }
  // The end of a simulation: detection off, no hits, no crossings, nothing suspended.
  void finish_run() { ws_.finish(); }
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

  // --- Conditional subsystems (framework/model/compiled_model_conditional.cpp) ---
  int num_conditionals() const { return static_cast<int>(L_->conditional.groups.size()); }
  const ConditionalGroup& conditional(int k) const { return L_->conditional.groups[static_cast<size_t>(k)]; }
  bool conditional_active(int k) const { return ws_.conditional_.active[static_cast<size_t>(k)] != 0; }
  // True for a member of a conditional subsystem that is not active now.
  bool dormant(int block) const { return ws_.dormant(block); }
  // At an event instant, after the modes settled: compares each group's level and
  // activity with the last instant's and acts on the changes (a triggered group
  // fires for this instant; an enabled one waking with states="reset" gets its
  // start states in x; one going to sleep with outputs="reset" its initial outputs).
  // `first` (the start time) only records the levels and the start values. True
  // when something changed that the outputs must be settled again for.
  bool switch_conditionals(double t, double* x, bool first);

  // Logged columns (expanded: a width-3 signal gives name[1..3]) and their values.
  const std::vector<std::string>& log_columns() const { return L_->log_columns; }
  const std::vector<std::string>& log_units() const { return L_->log_units; }  // per column
  void read_logs(double* row) const;

  // Algebraic loops (framework/model/compiled_model_loops.cpp). Each is torn: the
  // consumers of a torn signal read a guess slot, one unknown z per element, and
  // compute_outputs uses the unknowns as they are. IDA solves g(t, x, z) = z.
  const std::vector<AlgebraicLoop>& algebraic_loops() const { return L_->loops.loops; }
  int num_algebraic() const { return static_cast<int>(L_->loops.guess.size()); }
  const std::vector<std::string>& algebraic_names() const { return L_->loops.names; }  // "s.y", "v.y[2]"
  int loop_of_algebraic(int k) const { return L_->loops.loop_of[k]; }
  void get_algebraic(double* z) const { ws_.get_algebraic(z); }
  void set_algebraic(const double* z) { ws_.set_algebraic(z); }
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
  friend std::unique_ptr<CompiledModel> compile(Diagram diagram, std::shared_ptr<const ModelLayout> layout);
  friend class AnalyticJacobian;  // reads the layout to propagate sensitivities
  // The blocks of `diagram` on `layout`, which must have been compiled from a diagram
  // of the same structure; a new workspace, the constant blocks evaluated into it.
  CompiledModel(std::shared_ptr<const ModelLayout> layout, Diagram diagram);

  // Per block, diagram order: the block object of this run and the layout's offsets,
  // side by side so the evaluation loops read one table.
  struct Slot {
    const Block* block = nullptr;
    int in_first = 0;
    int out_first = 0;
    int x_offset = 0;
  };
  // The values this run starts from, which the blocks' parameters decide.
  struct Start {
    std::vector<double> states, nominals;
    std::vector<int> modes;
    std::vector<double> discrete_states;
  };
  Context context(const Slot& s, double t, const double* x, double* dx,
                  double* x_mut = nullptr, Access access = Access::None) const {
    return Context(t, ws_.in_ptr_.data() + s.in_first, L_->in_width.data() + s.in_first,
                   ws_.out_ptr_.data() + s.out_first, L_->out_width.data() + s.out_first,
                   x + s.x_offset, dx ? dx + s.x_offset : nullptr,
                   x_mut ? x_mut + s.x_offset : nullptr,
                   ws_.view_of_[static_cast<size_t>(&s - slots_.data())], access);
  }
  // One block evaluation of an order: the block, its context (built once, moved to
  // each evaluation's t and x), where its states start, its diagram index (for the
  // skip and follow flags). An order's steps lie flat, so an evaluation reads one
  // table and no layout vector.
  struct Step {
    const Block* block = nullptr;
    Context* context = nullptr;
    int x_offset = 0;
    int index = 0;
  };
  std::vector<Step> steps_of(const std::vector<int>& order);
  bool check_outputs(double t);
  // The first non-finite derivative into the workspace's record; false.
  bool report_derivatives(double t, const double* dx);
  // Evaluates the blocks of `order` (skipping discrete blocks not at a hit).
  void evaluate_outputs(double t, const double* x, const std::vector<Step>& order);
  // One update_modes over every block with modes; true if some mode changed.
  bool update_modes(double t, const double* x);
  void evaluate_constant_blocks();
  // initial_states: one pass of initialise hooks and outputs along the order.
  void initialize_pass(double t0, double* x);
  // initial_states: the conditional groups' initial outputs, every surface once (a
  // sleeping block's surface stays frozen), the levels and the dormant flags.
  void start_conditionals(double t0, const double* x);
  bool wake(size_t group, double* x);
  bool sleep(size_t group);

  std::shared_ptr<const ModelLayout> layout_;
  const ModelLayout* L_;  // layout_.get(), shared by every run of the same structure
  Diagram diagram_;
  std::vector<Slot> slots_;
  Start start_;
  Workspace ws_;
  std::vector<Context> contexts_;  // per block, diagram order, Access::None
  bool memo_unchecked_ = false;    // the memo's outputs are not yet scanned for non-finite values
  bool rows_compute_all_ = false;  // a signal outside the rows' cone was not finite: rows compute every output
  // The layout's orders as steps: continuous outputs, the surfaces' upstream blocks,
  // a row's, every output (instants), the blocks with states.
  std::vector<Step> continuous_steps_, zc_steps_, row_steps_, all_steps_, state_steps_;
};

// The most algebraic-loop unknowns a model may have: the loops' Newton solve
// (settle_loops) holds a dense n x n Jacobian, 200 MB at this size.
inline constexpr int kMaxLoopUnknowns = 5000;

// Checks and compiles a diagram; throws InputError naming the block and port for an
// unconnected or doubly connected input or a width mismatch. Algebraic loops are
// torn (framework/model/tearing.h); simulate() then solves the model with IDA.
std::unique_ptr<CompiledModel> compile(Diagram diagram);
// The same, on the layout of an earlier compile: nothing is sorted, torn or laid out
// again, only this diagram's blocks checked (check_widths) and a workspace built.
// The diagram must have the structure the layout was compiled from: the same blocks
// in the same order with same_structure() interfaces, the same connections and logs.
std::unique_ptr<CompiledModel> compile(Diagram diagram, std::shared_ptr<const ModelLayout> layout);

// True when two blocks lay out alike: the same ports, widths, feedthrough, states,
// modes, surfaces, discrete states and sample time. Everything else (parameter
// values, initial values, nominals) a run may change without compiling again.
bool same_structure(const Block& a, const Block& b);

// The strong components of the feedthrough graph that form loops, with the tearing
// compile() would choose.
std::vector<AlgebraicLoop> find_algebraic_loops(const Diagram& diagram);

}  // namespace blocksim
