// Samples (t_i, y_i) of one or more signals and their value at any t: linearly
// interpolated or held from the last sample. Shared by FromFile and
// RepeatingSequence. Times are non-decreasing; a time given twice is a jump (from
// then on the later sample's value holds), as in Simulink's From Workspace.
#pragma once

#include <string>
#include <vector>

namespace blocksim::blocks {

enum class Interpolation { Linear, Hold };

class TimeSeries {
 public:
  // values[c] is signal c, as long as times. ParamError naming `param` when times
  // decrease, have fewer than 2 samples or a time appears more than twice.
  TimeSeries(std::vector<double> times, std::vector<std::vector<double>> values, Interpolation how,
             const std::string& param);

  size_t signals() const { return values_.size(); }
  double first_time() const { return t_.front(); }
  double last_time() const { return t_.back(); }
  // Signal c at t within [first_time, last_time] (clamped beyond), and its slope there.
  double value(size_t c, double t) const;
  double slope(size_t c, double t) const;
  // The times in [t0, t_end] where a signal jumps or (linear) kinks: every sample
  // time for hold, and for linear every sample where the slope changes, which
  // includes the jumps.
  void breaks(double t0, double t_end, std::vector<double>& times) const;

 private:
  size_t segment(double t) const;  // i with t_i <= t < t_{i+1}, the later of equal times

  std::vector<double> t_;
  std::vector<std::vector<double>> values_;
  Interpolation how_;
};

}  // namespace blocksim::blocks
