// Pulse: a rectangular pulse train (Simulink's Pulse Generator, time based).
//   y = amplitude  for t >= delay and frac((t - delay)/period) < duty,  else 0
// The solver stops at every edge, delay + k*period and delay + (k + duty)*period.
// Ports: out y (scalar). Parameters: amplitude [-], period [s] > 0, duty [-] in
// (0, 1) (the pulse width as a fraction of the period), delay [s] >= 0.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Pulse : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Pulse(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double amplitude_, period_, duty_, delay_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
