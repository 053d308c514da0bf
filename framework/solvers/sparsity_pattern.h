// Sparse Jacobian structure for the solvers: a pattern in compressed sparse column
// form, its column colouring, and the coloured finite-difference Jacobian that needs
// one right-hand side per colour instead of one per state. Pure numerics on a
// pattern: where the pattern of a diagram comes from is framework/jacobian/.
#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace blocksim {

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
