#include "framework/io/envelope.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/io/csv_row_writer.h"

namespace blocksim {

EnvelopeSink::EnvelopeSink(double t_from, double t_to, std::size_t buckets)
    : t_from_(t_from), t_to_(t_to), pixels_{t_from, t_to, buckets} {
  if (!std::isfinite(t_from) || !std::isfinite(t_to) || !(t_from < t_to))
    throw InputError("plot range must be finite with start < end");
  if (buckets == 0) throw InputError("plot: no pixel columns");
}

void EnvelopeSink::begin(const std::vector<std::string>& columns, const std::vector<std::string>&) {
  columns_ = columns;
  width_ = columns.size();
  rows_ = 0;
  count_.assign(pixels_.count, 0);
  first_time_.assign(pixels_.count, 0);
  last_time_.assign(pixels_.count, 0);
  extremes_.assign(pixels_.count * width_, ColumnExtremes{});
}

void EnvelopeSink::write(const double* rows, std::size_t count) {
  for (std::size_t r = 0; r < count; ++r) add(rows + r * width_);
}

void EnvelopeSink::add(const double* row) {
  const double t = row[0];
  if (!(t >= t_from_ && t <= t_to_)) return;
  const std::size_t b = pixels_.of(t), base = b * width_, at = rows_++;
  if (count_[b]++ == 0) first_time_[b] = t;
  last_time_[b] = t;
  for (std::size_t c = 1; c < width_; ++c) extremes_[base + c].add(row[c], at);
}

std::vector<double> EnvelopeSink::reduced_rows() const {
  std::vector<double> out;
  for (std::size_t b = 0; b < pixels_.count; ++b) {
    if (count_[b] == 0) continue;
    const std::size_t base = b * width_;
    // One row: itself. More: the first extreme at the bucket's first time, the other
    // at its last (two rows: exactly those rows).
    for (int half = 0; half < (count_[b] == 1 ? 1 : 2); ++half) {
      out.push_back(half == 0 ? first_time_[b] : last_time_[b]);
      for (std::size_t c = 1; c < width_; ++c) {
        const ColumnExtremes& e = extremes_[base + c];
        const bool low = (half == 0) == e.low_first();
        out.push_back(low ? e.low : e.high);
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
