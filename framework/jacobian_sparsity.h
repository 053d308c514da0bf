// The structural sparsity of the ODE Jacobian d(dx/dt)/dx of a compiled model, its
// column colouring, and the coloured finite-difference Jacobian that needs one
// right-hand side per colour instead of one per state.
//
// Where the pattern comes from: state j (of block B) can influence derivative i (of
// block A) only if A's derivatives read an input whose signal is an output of B, or
// an output reachable from one of B's outputs through direct-feedthrough edges
// (the same graph the compiler sorts), or if A == B. It is conservative at block
// granularity, since a block declares which inputs each output reads but not which
// states: every output of a block with states may depend on all its states, and its
// derivatives on all its states and all its inputs. So the pattern is a superset of
// the true nonzeros exactly where a block's hook does not use something it could
// (a Chamber's volume output ignores its pressure state), never a subset.
#pragma once

#include <functional>
#include <vector>

namespace blocksim {

class CompiledModel;

// An n x n pattern in compressed sparse column form: the rows of column j are
// rows[col_start[j] .. col_start[j+1]), ascending. The diagonal is always present
// (SUNDIALS forms I - gamma J in place and would otherwise reallocate).
struct SparsityPattern {
  int n = 0;
  std::vector<int> col_start{0};
  std::vector<int> rows;

  int nonzeros() const { return static_cast<int>(rows.size()); }
  bool contains(int row, int col) const;
  // Largest col - row (upper) and row - col (lower) over the nonzeros.
  int upper_bandwidth() const;
  int lower_bandwidth() const;
  // The transpose's column starts and rows, i.e. this pattern by rows (CSR).
  void by_rows(std::vector<int>& row_start, std::vector<int>& cols) const;

  static SparsityPattern dense(int n);
  // From (row, col) pairs (duplicates allowed); adds the diagonal.
  static SparsityPattern from_entries(int n, std::vector<std::pair<int, int>> entries);
};

// The pattern of a compiled model's Jacobian (see the file comment). Linear in the
// size of the feedthrough graph times the typical fan-out of a state's influence.
SparsityPattern jacobian_sparsity(const CompiledModel& model);

// Columns grouped so that no two columns of a group share a row (greedy distance-2
// colouring in column order): perturbing every column of a group at once still
// gives each column's entries undisturbed. At least as many colours as the longest
// row has entries.
struct ColumnColouring {
  int colours = 0;
  std::vector<int> colour;       // per column
  std::vector<int> group_start;  // columns of colour c: columns[group_start[c] .. group_start[c+1])
  std::vector<int> columns;
};
ColumnColouring colour_columns(const SparsityPattern& pattern);

// Forward-difference Jacobian on a pattern, one right-hand side per colour. The
// values come out in the pattern's CSC order. Holds its work vectors, so evaluate
// allocates nothing.
class ColouredJacobian {
 public:
  // f(x, dx): the right-hand side at fixed time; returns 0 on success, otherwise the
  // code to pass on (the caller's solver decides whether it is recoverable).
  using Rhs = std::function<int(const double* x, double* dx)>;

  explicit ColouredJacobian(SparsityPattern pattern);
  const SparsityPattern& pattern() const { return pattern_; }
  const ColumnColouring& colouring() const { return colouring_; }

  // J(r, j) = (f(x + inc_j e_j + other columns of j's colour)_r - f0_r) / inc_j for
  // every nonzero; `inc` is per column. Returns the first non-zero code of f.
  int evaluate(const Rhs& f, const double* x, const double* f0, const double* inc, double* values);

 private:
  SparsityPattern pattern_;
  ColumnColouring colouring_;
  std::vector<double> x_work_, f_work_;
};

}  // namespace blocksim
