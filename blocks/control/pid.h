// PID: parallel-form PID controller with filtered derivative, setpoint weights,
// feed-forward, tracking, output limits and anti-windup (MODEL.md 1.6; Simulink's PID
// Controller, parallel form; setpoint weighting and tracking as in Astrom & Hagglund,
// Advanced PID Control, ISA 2006, sec. 3.4 and 3.5).
// Its error terms, from the error e (structure = error) or from the setpoint r and the
// measurement y (structure = setpoint):
//   ep = e, ei = e, ed = e                       (structure = error)
//   ep = b r - y, ei = r - y, ed = c r - y       (structure = setpoint; c = 0 is the
//                                                 derivative on the measurement)
//   D     = N*(Kd*ed - F),   dF/dt = N*(Kd*ed - F)     (D = Kd * N*s/(s+N) ed)
//   u_pre = Kp*ep + I + D + uff,   u = clamp(u_pre, umin, umax)
//   dI/dt = Ki*ei + Kb*(u - u_pre)          anti_windup = "back-calculation"
//         = 0 if saturated and Ki*ei pushes further out, else Ki*ei   "clamping"
//         = Ki*ei                                                      "none"
//         (+ Kt*(track - u) with tracking on: the integrator follows an external
//          signal, for bumpless transfer between controllers)
// uff is the feed-forward input (feedforward = true), else 0.
// At the start time F = Kd*ed(t0) (so D(t0) = 0, no derivative kick) and I = 0.
// Ports: in e, or in r and y; in uff (feedforward); in track (tracking); out u
// (saturated), out u_unsat (u_pre, for diagnosis).
// States: I [units of u], F [units of Kd*e]. Parameters: Kp, Ki [1/s], Kd [s], N [rad/s],
// Kb [1/s], umin, umax (may be -inf/inf, umin < umax), anti_windup (text), structure,
// b, c [-], feedforward, tracking (bool), Kt [1/s].
// Partials: with g = d u_pre/d(inputs, I, F) (per input Kp*dep + N*Kd*ded, 1 for uff,
// 1 for I, -N for F) and s = 1 inside [umin, umax], 0 beyond: d u_unsat = g,
// d u = s*g, d(dF/dt) = (N*Kd*ded, -N), d(dI/dt) = Ki*dei + Kb*(s - 1)*g
// (back-calculation), Ki*dei or 0 while clamped (clamping), Ki*dei (none), plus
// Kt*(d track - s*g) with tracking.
#pragma once

#include <vector>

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
  // One input of the error terms and how ep, ei, ed depend on it.
  struct ErrorInput {
    InputPort port;
    double dep, dei, ded;
  };
  struct Terms {
    double ep = 0, ei = 0, ed = 0, uff = 0;
  };
  // The terms as the hook may read them: when neither Kp nor Kd is set the outputs
  // do not depend on the error inputs, so outputs() and initialize() must not read
  // them (they may not be computed yet); derivatives() always may.
  Terms terms(const Context& c, bool all_inputs) const;
  double unsaturated(const Context& c, const Terms& t) const;
  bool clamped(double u_pre, double di) const;

  PidSettings pid_;
  double kt_;
  bool feeds_through_;
  std::vector<ErrorInput> error_inputs_;
  bool feedforward_, tracking_;
  InputPort uff_, track_;
  OutputPort u_;
  OutputPort u_unsat_;
  State i_;
  State f_;
};

}  // namespace blocksim::blocks
