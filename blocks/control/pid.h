// PID: parallel-form PID controller with filtered derivative, output limits and
// anti-windup (MODEL.md 1.6; Simulink's PID Controller, parallel form).
//   D     = N*(Kd*e - F),   dF/dt = N*(Kd*e - F)     (D = Kd * N*s/(s+N) e)
//   u_pre = Kp*e + I + D,   u = clamp(u_pre, umin, umax)
//   dI/dt = Ki*e + Kb*(u - u_pre)           anti_windup = "back-calculation"
//         = 0 if saturated and Ki*e pushes further out, else Ki*e   "clamping"
//         = Ki*e                                                    "none"
// At the start time F = Kd*e(t0) (so D(t0) = 0, no derivative kick) and I = 0.
// Ports: in e (scalar error), out u (saturated), out u_unsat (u_pre, for diagnosis).
// States: I [units of u], F [units of Kd*e]. Parameters: Kp, Ki [1/s], Kd [s], N [rad/s],
// Kb [1/s], umin, umax (may be -inf/inf, umin < umax), anti_windup (text).
// Partials, with g = (Kp + N*Kd, 1, -N) = d u_pre/d(e, I, F) and s = 1 inside
// [umin, umax], 0 beyond: d u_unsat = g, d u = s*g, d(dF/dt) = (N*Kd, 0, -N),
// d(dI/dt) = (Ki, 0, 0) + Kb*(s - 1)*g (back-calculation), (Ki, 0, 0) or 0 while
// clamped (clamping), (Ki, 0, 0) (none).
#pragma once

#include "blocks/control/pid_settings.h"
#include "framework/block.h"

namespace blocksim::blocks {

class Pid : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Pid(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;
  void initialize(const Context& c) const override;

 private:
  // The error as outputs() and initialize() may read it: when neither Kp nor Kd is set
  // the outputs do not depend on e, so e may not be computed yet and must not be read.
  double error(const Context& c) const { return feeds_through_ ? c.in(e_) : 0.0; }

  PidSettings pid_;
  bool feeds_through_;
  InputPort e_;
  OutputPort u_;
  OutputPort u_unsat_;
  State i_;
  State f_;
};

}  // namespace blocksim::blocks
