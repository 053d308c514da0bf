// SecondOrderIntegrator: integrates its input twice, with x held between limits
// (Simulink's Second-Order Integrator, "reinitialise dx/dt when x reaches saturation").
//   free:          dx/dt = v,  dv/dt = u
//   at a limit:    dx/dt = 0,  dv/dt = 0, v = 0, while u pushes into the limit
// The mode "limit" is -1 (x held at lower), 0 (free) or +1 (x held at upper). The
// surfaces "lower" = x - lower and "upper" = x - upper locate the arrival; there
// on_crossing sets x to the limit and v to 0 (a perfectly plastic stop). The
// surface "release" (while held: u at the upper limit, -u at the lower; else 1)
// locates the input turning away from the limit, which frees x.
// Ports: in u (scalar, d2x/dt2), out x, out v (scalars; no direct feedthrough).
// States: x, v. Modes: limit.
// Parameters: x0, v0 [-], lower (may be -inf), upper (may be inf), lower < upper,
//   x0 in [lower, upper].
// Partials: free: dx/dt = v, dv/dt = u; held: 0. The outputs are the states.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class SecondOrderIntegrator : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit SecondOrderIntegrator(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void initialize(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;
  void on_crossing(const Context& c) const override;

 private:
  double lower_, upper_;
  InputPort u_;
  OutputPort x_out_, v_out_;
  State x_, v_;
  ZeroCrossing lower_zc_, upper_zc_, release_;
  Mode limit_;
};

}  // namespace blocksim::blocks
