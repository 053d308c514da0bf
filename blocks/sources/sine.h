// Sine: a sine wave and its exact time derivative.
//   y  = bias + amplitude * sin(2*pi*frequency*t + phase)
//   dy = 2*pi*frequency * amplitude * cos(2*pi*frequency*t + phase)
// Ports: out y, out dy (scalars). Parameters: amplitude [-], frequency [Hz], phase [rad],
// bias [-]. `dy` is analytic so a feedforward (the cascade's dx_ref/dt) needs no
// numerical differentiation.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Sine : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Sine(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double amplitude_;
  double omega_;  // rad/s
  double phase_;
  double bias_;
  OutputPort y_;
  OutputPort dy_;
};

}  // namespace blocksim::blocks
