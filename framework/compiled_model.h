// The executable form of a diagram: execution order, one contiguous signal buffer,
// one state vector layout. Evaluating it allocates nothing and looks nothing up by
// name; per-block pointer tables are built once, at compile time.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/diagram.h"

namespace blocksim {

// Where a non-finite value appeared, for the solver's error message.
struct NonFinite {
  double time = 0;
  std::string what;  // "output 'plant/valve.Av'" or "derivative of state 'plant/piston.v'"
  double value = 0;
};

// One strong component of the direct-feedthrough graph.
struct AlgebraicLoop {
  std::vector<std::string> ports;  // "block.port" of every output in the loop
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
  // its inputs computed (twice over, so chains of initialising blocks settle).
  std::vector<double> initial_states(double t0);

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

  // Logged columns (expanded: a width-3 signal gives name[1..3]) and their values.
  const std::vector<std::string>& log_columns() const { return log_columns_; }
  const std::vector<std::string>& log_units() const { return log_units_; }  // per column
  void read_logs(double* row) const;

 private:
  friend std::unique_ptr<CompiledModel> compile(Diagram diagram);
  explicit CompiledModel(Diagram diagram) : diagram_(std::move(diagram)) {}

  struct Slot {
    const Block* block = nullptr;
    int in_first = 0;
    int out_first = 0;
    int x_offset = 0;
  };
  Context context(const Slot& s, double t, const double* x, double* dx,
                  double* x_mut = nullptr) const {
    return Context(t, in_ptr_.data() + s.in_first, in_width_.data() + s.in_first,
                   out_ptr_.data() + s.out_first, out_width_.data() + s.out_first,
                   x + s.x_offset, dx ? dx + s.x_offset : nullptr,
                   x_mut ? x_mut + s.x_offset : nullptr);
  }
  bool check_outputs(double t);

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
};

// Checks and compiles a diagram; throws InputError naming the block and port for an
// unconnected or doubly connected input, a width mismatch, or an algebraic loop.
std::unique_ptr<CompiledModel> compile(Diagram diagram);

// The strong components of the feedthrough graph that form loops (for `check`).
std::vector<AlgebraicLoop> find_algebraic_loops(const Diagram& diagram);

}  // namespace blocksim
