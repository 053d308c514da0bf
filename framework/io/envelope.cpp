#include "framework/io/envelope.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/io/csv_row_writer.h"

namespace blocksim {

EnvelopeSink::EnvelopeSink(double t_from, double t_to, std::size_t buckets)
    : t_from_(t_from), t_to_(t_to), buckets_(buckets) {
  if (!std::isfinite(t_from) || !std::isfinite(t_to) || !(t_from < t_to))
    throw InputError("plot range must be finite with start < end");
  if (buckets == 0) throw InputError("plot: no pixel columns");
}

void EnvelopeSink::begin(const std::vector<std::string>& columns, const std::vector<std::string>&) {
  columns_ = columns;
  width_ = columns.size();
  count_.assign(buckets_, 0);
  first_time_.assign(buckets_, 0);
  last_time_.assign(buckets_, 0);
  low_.assign(buckets_ * width_, 0);
  high_.assign(buckets_ * width_, 0);
  low_first_.assign(buckets_ * width_, 1);
}

void EnvelopeSink::write(const double* rows, std::size_t count) {
  for (std::size_t r = 0; r < count; ++r) add(rows + r * width_);
}

void EnvelopeSink::add(const double* row) {
  const double t = row[0];
  if (!(t >= t_from_ && t <= t_to_)) return;
  const double at = (t - t_from_) / (t_to_ - t_from_) * static_cast<double>(buckets_);
  const std::size_t b = std::min(buckets_ - 1, static_cast<std::size_t>(at));
  const std::size_t base = b * width_;
  if (count_[b]++ == 0) {
    first_time_[b] = t;
    std::copy(row, row + width_, low_.begin() + static_cast<std::ptrdiff_t>(base));
    std::copy(row, row + width_, high_.begin() + static_cast<std::ptrdiff_t>(base));
  }
  last_time_[b] = t;
  for (std::size_t c = 1; c < width_; ++c) {
    // A new extreme replaces the old; which of the two came first decides their order.
    if (row[c] < low_[base + c]) low_[base + c] = row[c], low_first_[base + c] = 0;
    if (row[c] > high_[base + c]) high_[base + c] = row[c], low_first_[base + c] = 1;
  }
}

std::vector<double> EnvelopeSink::reduced_rows() const {
  std::vector<double> out;
  for (std::size_t b = 0; b < buckets_; ++b) {
    if (count_[b] == 0) continue;
    const std::size_t base = b * width_;
    // One row: itself. More: the first extreme at the bucket's first time, the other
    // at its last (two rows: exactly those rows).
    for (int half = 0; half < (count_[b] == 1 ? 1 : 2); ++half) {
      out.push_back(half == 0 ? first_time_[b] : last_time_[b]);
      for (std::size_t c = 1; c < width_; ++c) {
        const bool low = (half == 0) == static_cast<bool>(low_first_[base + c]);
        out.push_back(low ? low_[base + c] : high_[base + c]);
      }
    }
  }
  return out;
}

void EnvelopeSink::write_csv(std::ostream& out) const {
  CsvRowWriter csv(out);
  csv.begin(columns_, {});
  const std::vector<double> rows = reduced_rows();
  csv.write(rows.data(), width_ ? rows.size() / width_ : 0);
  csv.flush();
}

}  // namespace blocksim
