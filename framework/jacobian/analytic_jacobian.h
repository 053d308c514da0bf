// The model's Jacobian J = d(dx/dt)/dx assembled by the chain rule from the blocks'
// own partial derivatives (Block::partials), instead of by finite differences.
//
// Forward sensitivities along the evaluation order: for a direction s in state
// space, the tangent of every signal is
//   dy_b = (dy/du)_b du_b + (dy/dx)_b s_b     (du_b: the tangents of b's input signals)
// block after block in the outputs order, then d(dx/dt)_b = (df/du)_b du_b + (df/dx)_b s_b.
// With s the sum of the unit vectors of one column colour of the Jacobian pattern
// (framework/jacobian/jacobian_sparsity.h) a sweep gives all of that colour's columns exactly,
// since no two of them share a row. One Jacobian thus costs one outputs pass, one
// partials call per block and one tangent sweep per colour (6 for the cascade
// actuator, at any number of copies); no increment to choose, no truncation error.
// The tangents live in a buffer parallel to the signal buffer, so the sweep is
// O(blocks) and sparse wherever the diagram is.
//
// Which blocks must provide partials: every continuous block with inputs or states
// whose outputs reach some state's derivative. Sources without states (Step, Sine,
// Constant) and discrete blocks (their outputs hold between hits) have zero
// sensitivity and need none; blocks that feed only logs and sinks do not matter.
// Conditional subsystems: a sleeping group's blocks contribute nothing (their
// outputs hold, their derivatives are 0), so their rows are zero while it sleeps.
// Modes: the partials are those of the current modes, as the outputs are (the
// outputs are computed first at the same point, which updates modes that follow
// their signals). Algebraic loops: not handled. Such a model runs on IDA, whose
// Jacobian stays its own difference quotients; unavailable_reason says so.
#pragma once

#include <string>
#include <vector>

#include "framework/jacobian/jacobian_sparsity.h"

namespace blocksim {

class CompiledModel;

class AnalyticJacobian {
 public:
  // "" when the model has an analytic Jacobian; else why not, naming the first
  // block that matters and provides no partials.
  static std::string unavailable_reason(const CompiledModel& model);

  // `pattern` must contain the structural nonzeros (jacobian_sparsity(model) does).
  // Throws std::logic_error when unavailable_reason(model) is not "".
  AnalyticJacobian(CompiledModel& model, SparsityPattern pattern);
  const SparsityPattern& pattern() const { return pattern_; }
  int colours() const { return colouring_.colours; }

  // J's nonzeros at (t, x) in the pattern's CSC order; leaves the model's outputs
  // computed at (t, x). False on a non-finite output or partial derivative.
  bool evaluate(double t, const double* x, double* values);

 private:
  // Per block: it must provide partials (see the file comment).
  static std::vector<char> needs_partials(const CompiledModel& model);
  // The sweeps as flat lists, built once: each row is one output element (in the
  // outputs order, a block evaluated twice has its rows twice) or one state
  // derivative, the sum of its terms mat_[m] * tangent_[src]. Reading the blocks'
  // objects and port tables in every sweep made the analytic Jacobian slower than
  // the coloured differences at 1000 actuators (bench_scaling): cache misses.
  struct Term {
    int m, src;
  };
  struct Row {
    int dst, term_end;
  };
  void add_row(std::vector<Row>& rows, std::vector<Term>& terms, int dst, int b, int row,
               const std::vector<int>& inputs, int x_offset);
  static void sweep(const std::vector<Row>& rows, const std::vector<Term>& terms, const double* mat, double* tan);

  CompiledModel& model_;
  SparsityPattern pattern_;
  ColumnColouring colouring_;
  std::vector<char> active_;         // per block: has partials that take part
  std::vector<int> mat_at_, cols_;   // per block: its matrix in mat_, its column count
  std::vector<int> ny_, nu_;         // per block: output and input elements
  std::vector<int> out_row_;         // per global output: row of its first element
  std::vector<int> in_col_;          // per global input: column of its first element
  std::vector<double> mat_;          // every active block's partials, row-major
  // Signal tangents, then the direction's state components (the seed), then the
  // state derivatives' tangents: one buffer the terms index.
  std::vector<double> tangent_;
  int seed_at_ = 0, dx_at_ = 0;
  std::vector<Term> out_terms_, dx_terms_;
  std::vector<Row> out_rows_, dx_rows_;
};

}  // namespace blocksim
