// Chirp: a sine whose frequency sweeps from f0 at t = 0 to f1 at t = T (and on at
// the same law beyond T), Simulink's Chirp Signal and MATLAB's chirp():
//   y = amplitude * sin(phi(t))
//   linear:       f(t) = f0 + (f1 - f0) t/T,  phi = 2 pi (f0 t + (f1 - f0) t^2 / (2 T))
//   logarithmic:  f(t) = f0 r^(t/T), r = f1/f0,  phi = 2 pi f0 T (r^(t/T) - 1) / ln r
// (phi is the integral of 2 pi f, so the phase is continuous: no jump, no stop).
// Ports: out y (scalar). Parameters: amplitude [-], f0 [Hz], f1 [Hz] (> 0 and
// f0 != f1 for logarithmic), T [s] > 0, sweep (linear, logarithmic).
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Chirp : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Chirp(const Params& p);
  void outputs(const Context& c) const override;
  // The instantaneous frequency f(t) [Hz].
  double frequency(double t) const;
  double phase(double t) const;

 private:
  double amplitude_, f0_, f1_, t_;
  bool logarithmic_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
