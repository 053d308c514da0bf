// FromFile: plays back signals recorded in a CSV file (Simulink's From File / From
// Spreadsheet). The file has a header row; one column is the time, the others are
// signals chosen by name (tables/csv_file.h). Between samples:
//   linear: y = y_i + (y_{i+1} - y_i) (t - t_i)/(t_{i+1} - t_i);   hold: y = y_i
// A time written twice is a jump. Beyond the recorded times (extrapolation):
//   hold: the first/last sample;  zero: 0;  linear: the first/last segment continued.
// The solver stops at every jump and kink of the data (every sample time for hold),
// so an edge in the file is never smeared.
// Ports: out y (width = number of columns).
// Parameters: file (path, relative to the diagram), time_column (text), columns
// (comma-separated names; empty: every column but the time, in file order),
// interpolation, extrapolation.
#pragma once

#include <memory>

#include "blocks/sources/time_series.h"
#include "framework/block.h"

namespace blocksim::blocks {

class FromFile : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit FromFile(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  enum class Beyond { Hold, Zero, Linear };
  double value(size_t signal, double t) const;

  std::unique_ptr<TimeSeries> series_;
  Beyond beyond_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
