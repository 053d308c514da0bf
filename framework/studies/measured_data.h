// Measured data for parameter estimation (`blocksim fit --data`): a CSV with a header
// line of column names, one of them the time, and one row of numbers per sample; and
// the linear interpolation that puts a model's logged output onto the data's times,
// which need not be the output grid.
//
// The CSV contract (docs/fitting.md): comma-separated, a header line first (names
// trimmed, surrounding double quotes removed), every later non-empty line a row with
// one finite number per column, time strictly increasing. Lines starting with '#'
// are comments. A violation is an InputError "FILE:LINE: error: ..." naming the
// column.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace blocksim {

class MeasuredData {
 public:
  // Throws InputError for a malformed file (FILE:LINE) or a missing time column,
  // IoError when it cannot be read.
  static MeasuredData read(const std::string& path, const std::string& time_column = "time");

  const std::string& file() const { return file_; }
  const std::vector<std::string>& columns() const { return columns_; }  // header order
  const std::vector<double>& time() const { return values_[time_index_]; }
  bool has_column(const std::string& name) const;
  // InputError "FILE: no column 'NAME' (columns: ...; did you mean ...)" when absent.
  const std::vector<double>& column(const std::string& name) const;

 private:
  std::string file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> values_;  // per column
  size_t time_index_ = 0;
};

// The piecewise-linear interpolant of (t, y) at every time of `at`. t strictly
// increasing, at least one sample; each `at` must lie in [t.front(), t.back()]
// (std::invalid_argument otherwise).
std::vector<double> interpolate_linear(std::span<const double> t, std::span<const double> y,
                                       std::span<const double> at);

}  // namespace blocksim
