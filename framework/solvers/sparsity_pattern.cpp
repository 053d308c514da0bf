#include "framework/solvers/sparsity_pattern.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace blocksim {

bool SparsityPattern::contains(int row, int col) const {
  auto first = rows.begin() + col_start[col], last = rows.begin() + col_start[col + 1];
  return std::binary_search(first, last, row);
}

int SparsityPattern::upper_bandwidth() const {
  int mu = 0;
  for (int j = 0; j < n; ++j)
    if (col_start[j + 1] > col_start[j]) mu = std::max(mu, j - rows[col_start[j]]);
  return mu;
}

int SparsityPattern::lower_bandwidth() const {
  int ml = 0;
  for (int j = 0; j < n; ++j)
    if (col_start[j + 1] > col_start[j]) ml = std::max(ml, rows[col_start[j + 1] - 1] - j);
  return ml;
}

void SparsityPattern::by_rows(std::vector<int>& row_start, std::vector<int>& cols) const {
  row_start.assign(n + 1, 0);
  for (int r : rows) ++row_start[r + 1];
  for (int i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
  cols.resize(rows.size());
  std::vector<int> next(row_start.begin(), row_start.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int k = col_start[j]; k < col_start[j + 1]; ++k) cols[next[rows[k]]++] = j;
}

SparsityPattern SparsityPattern::dense(int n) {
  SparsityPattern p;
  p.n = n;
  p.col_start.resize(n + 1);
  p.rows.reserve(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    p.col_start[j] = j * n;
    for (int i = 0; i < n; ++i) p.rows.push_back(i);
  }
  p.col_start[n] = n * n;
  return p;
}

SparsityPattern SparsityPattern::from_entries(int n, std::vector<std::pair<int, int>> entries) {
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i);
  // Sort by column, then row.
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  SparsityPattern p;
  p.n = n;
  p.col_start.assign(n + 1, 0);
  p.rows.reserve(entries.size());
  for (const auto& [r, c] : entries) {
    assert(r >= 0 && r < n && c >= 0 && c < n);
    ++p.col_start[c + 1];
    p.rows.push_back(r);
  }
  for (int j = 0; j < n; ++j) p.col_start[j + 1] += p.col_start[j];
  return p;
}

ColumnColouring colour_columns(const SparsityPattern& p) {
  std::vector<int> row_start, cols;
  p.by_rows(row_start, cols);
  ColumnColouring c;
  c.colour.assign(p.n, -1);
  // forbidden[k] == j: colour k is taken by a column sharing a row with column j.
  std::vector<int> forbidden;
  for (int j = 0; j < p.n; ++j) {
    for (int k = p.col_start[j]; k < p.col_start[j + 1]; ++k) {
      int r = p.rows[k];
      for (int m = row_start[r]; m < row_start[r + 1]; ++m) {
        int other = c.colour[cols[m]];
        if (other >= 0) forbidden[other] = j;
      }
    }
    int colour = 0;
    while (colour < c.colours && forbidden[colour] == j) ++colour;
    if (colour == c.colours) {
      ++c.colours;
      forbidden.push_back(-1);
    }
    c.colour[j] = colour;
  }
  c.group_start.assign(c.colours + 1, 0);
  for (int j = 0; j < p.n; ++j) ++c.group_start[c.colour[j] + 1];
  for (int k = 0; k < c.colours; ++k) c.group_start[k + 1] += c.group_start[k];
  c.columns.resize(p.n);
  std::vector<int> next(c.group_start.begin(), c.group_start.end() - 1);
  for (int j = 0; j < p.n; ++j) c.columns[next[c.colour[j]]++] = j;
  return c;
}

ColouredJacobian::ColouredJacobian(SparsityPattern pattern)
    : pattern_(std::move(pattern)), colouring_(colour_columns(pattern_)),
      x_work_(pattern_.n), f_work_(pattern_.n) {}

int ColouredJacobian::evaluate(const Rhs& f, const double* x, const double* f0, const double* inc,
                               double* values) {
  const int n = pattern_.n;
  std::copy(x, x + n, x_work_.begin());
  const int* cols = colouring_.columns.data();
  for (int c = 0; c < colouring_.colours; ++c) {
    const int* first = cols + colouring_.group_start[c];
    const int* last = cols + colouring_.group_start[c + 1];
    for (const int* j = first; j != last; ++j) x_work_[*j] += inc[*j];
    if (int code = f(x_work_.data(), f_work_.data()); code != 0) return code;
    for (const int* j = first; j != last; ++j) {
      x_work_[*j] = x[*j];
      const double inv = 1.0 / inc[*j];
      for (int k = pattern_.col_start[*j]; k < pattern_.col_start[*j + 1]; ++k) {
        const int r = pattern_.rows[k];
        values[k] = (f_work_[r] - f0[r]) * inv;
      }
    }
  }
  return 0;
}

}  // namespace blocksim
