// DiscreteIntegrator: accumulates K*u over the sample hits (Simulink's Discrete-Time
// Integrator), with the output clamped to [lower, upper].
//   forward-euler:  y[k] = x[k],               x[k+1] = x[k] + K*Ts*u[k]
//   backward-euler: y[k] = x[k] + K*Ts*u[k],   x[k+1] = y[k]
//   trapezoidal:    y[k] = x[k] + K*Ts/2*u[k], x[k+1] = y[k] + K*Ts/2*u[k]
//   x[0] = x0; y and x are kept within [lower, upper]
// Forward Euler has no direct feedthrough (it breaks discrete loops); the others do.
// Ports: in u (any width, at the block's rate), out y (width of u).
// Discrete states: x (width of u). Parameters: K [-], x0 [-], method (text),
// upper [-] (may be inf), lower [-] (may be -inf), Ts [s], offset [s].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class DiscreteIntegrator : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit DiscreteIntegrator(const Params& p);
  void outputs(const Context& c) const override;
  void update(const Context& c) const override;

 private:
  enum class Method { ForwardEuler, BackwardEuler, Trapezoidal };
  double gain_;  // K*Ts: the weight of one sample
  Method method_;
  double lower_, upper_;
  InputPort u_;
  OutputPort y_;
  DiscreteState x_;
};

}  // namespace blocksim::blocks
