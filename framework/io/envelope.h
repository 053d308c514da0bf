// The plot's reduction of a long run: the span [t_from, t_to] is cut into one bucket
// per pixel column, and each bucket keeps, per column, its smallest and largest
// value and which came first (pixel_columns.h, as envelope_rows). Drawn as lines, the two rows a bucket gives trace the
// min/max envelope of every signal, so a peak one sample wide is not lost, and
// gnuplot gets at most two rows per pixel column whatever the length of the run.
// A bucket of one or two rows gives exactly those rows, so a short run is drawn
// from its own samples. Rows outside the span (`--plot-range`) are left out.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "framework/io/pixel_columns.h"
#include "framework/simulation/row_sink.h"

namespace blocksim {

class EnvelopeSink : public RowSink {
 public:
  // InputError unless t_from < t_to (both finite) and buckets > 0.
  EnvelopeSink(double t_from, double t_to, std::size_t buckets);
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override;
  void write(const double* rows, std::size_t count) override;

  // The reduced rows in time order (row-major, the columns of begin()).
  std::vector<double> reduced_rows() const;
  // Them as CSV ("time,..." header, as write_csv).
  void write_csv(std::ostream& out) const;
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void add(const double* row);
  double t_from_, t_to_;
  PixelColumns pixels_;
  std::size_t width_ = 0, rows_ = 0;
  std::vector<std::string> columns_;
  std::vector<std::size_t> count_;                // per bucket
  std::vector<double> first_time_, last_time_;    // per bucket
  std::vector<ColumnExtremes> extremes_;          // per bucket and column
};

}  // namespace blocksim
