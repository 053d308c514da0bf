// Step: jumps from `initial` to `final` at time `time`.
//   y = initial for t < time,  y = final for t >= time
// Ports: out y (scalar). Parameters: time [s], initial [-], final [-].
// The edge is reported as a discontinuity so the solver restarts exactly there.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Step : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Step(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double time_;
  double initial_;
  double final_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
