// PiecewiseSine: a sine whose frequency switches at given times without a jump in phase.
//   theta(t) = phase + 2*pi * integral_0^t f(s) ds,  f = frequencies[i] between
//              switch_times[i-1] and switch_times[i]
//   y  = bias + amplitude * sin(theta),  dy = 2*pi*f(t) * amplitude * cos(theta)
// Ports: out y, out dy (scalars). Parameters: amplitude [-], bias [-], frequencies [Hz]
// (vector), switch_times [s] (vector, one fewer than frequencies, increasing),
// phase [rad]. y is continuous at a switch but dy jumps, so the switches are
// reported as discontinuities.
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class PiecewiseSine : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit PiecewiseSine(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double amplitude_;
  double bias_;
  std::vector<double> omega_;  // rad/s of each segment
  std::vector<double> switch_times_;
  // Segment i runs theta = theta_start_[i] + omega_[i]*(t - t_start_[i]); the starts
  // are accumulated once here so outputs() needs no integral.
  std::vector<double> t_start_;
  std::vector<double> theta_start_;
  OutputPort y_;
  OutputPort dy_;
};

}  // namespace blocksim::blocks
