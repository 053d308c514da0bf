// Square: a square wave (Simulink's Signal Generator, square), amplitude*sign(sin):
//   y = +amplitude for frac(f t + phase/(2 pi)) < 1/2, -amplitude otherwise
// The solver stops at every edge.
// Ports: out y (scalar). Parameters: amplitude [-], frequency [Hz] > 0, phase [rad].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Square : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Square(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double amplitude_, period_, start_;  // start: the time where a cycle begins (<= 0)
  OutputPort y_;
};

// Sawtooth: a sawtooth wave (Simulink's Signal Generator, sawtooth), rising from
// -amplitude to +amplitude over each period and jumping back:
//   y = amplitude * (2 frac(f t + phase/(2 pi)) - 1)
// The solver stops at every jump.
// Ports: out y (scalar). Parameters: amplitude [-], frequency [Hz] > 0, phase [rad].
class Sawtooth : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Sawtooth(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;

 private:
  double amplitude_, period_, start_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
