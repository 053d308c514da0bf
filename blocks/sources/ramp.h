// Ramp: a constant until `start`, then rising with slope `slope`.
//   y = initial + slope * max(0, t - start)
// Ports: out y (scalar). Parameters: slope [1/s], start [s], initial [-].
// The kink at `start` is reported as a discontinuity.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Ramp : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Ramp(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double slope_;
  double start_;
  double initial_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
