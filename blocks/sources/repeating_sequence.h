// RepeatingSequence: a waveform given by points (t_i, y_i), t from 0 to the
// period, repeated forever (Simulink's Repeating Sequence):
//   y(t) = w(t mod period),  period = last time,  w linear between the points
// A time written twice is a jump. The solver stops at every point of every period
// where the slope changes.
// Ports: out y (scalar). Parameters: times [s] (starting at 0, non-decreasing, last > 0),
// values [-] (as many).
#pragma once

#include <memory>

#include "blocks/sources/time_series.h"
#include "framework/block.h"

namespace blocksim::blocks {

class RepeatingSequence : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit RepeatingSequence(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  std::unique_ptr<TimeSeries> wave_;
  double period_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
