// DiscretePID: the PID block's controller (blocks/control/pid.h) run at sample hits,
// as a real-time implementation would (Simulink's Discrete PID Controller, parallel).
//   D[k]     = N*(Kd*e[k] - F[k]),  F the filter state of dF/dt = N*(Kd*e - F) discretised:
//     derivative = backward-euler:  F[k] = (F[k-1] + Ts*N*Kd*e[k]) / (1 + Ts*N)
//     derivative = tustin:          F[k] = ((1 - Ts*N/2)*F[k-1] + Ts*N/2*Kd*(e[k] + e[k-1])) / (1 + Ts*N/2)
//   u_pre[k] = Kp*e[k] + I[k] + D[k],   u[k] = clamp(u_pre[k], umin, umax)
//   I[k+1]   = I[k] + Ts*(Ki*e[k] + Kb*(u[k] - u_pre[k]))     anti_windup = back-calculation
//            = I[k] + Ts*Ki*e[k], or I[k] if saturated and Ki*e pushes further  clamping
//            = I[k] + Ts*Ki*e[k]                                                 none
// The integral is forward Euler (Simulink's default), so u[k] never waits on itself.
// At the start I = 0 and the filter rests on the initial error (F[-1] = Kd*e[0],
// e[-1] = e[0]), so D[0] = 0: no derivative kick, as the continuous PID.
// Backward Euler keeps the filter stable for any Ts*N; Tustin matches the continuous
// filter's phase better and needs Ts*N < 2 to avoid a ringing (negative) pole.
// Ports: in e (scalar error, at the block's rate), out u (saturated), out u_unsat.
// Discrete states: I, F (F[k-1]), e_prev (e[k-1]). Parameters: as PID (Kp, Ki [1/s],
// Kd [s], N [rad/s], Kb [1/s], umin, umax, anti_windup), derivative (text), Ts [s], offset [s].
#pragma once

#include "blocks/control/pid_settings.h"
#include "framework/block.h"

namespace blocksim::blocks {

class DiscretePid : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit DiscretePid(const Params& p);
  void outputs(const Context& c) const override;
  void update(const Context& c) const override;
  void initialize(const Context& c) const override;

 private:
  struct Step {
    double e, f, u_pre, u;
  };
  Step step(const Context& c) const;
  double error(const Context& c) const { return feeds_through_ ? c.in(e_) : 0.0; }

  PidSettings pid_;
  double ts_;
  bool tustin_;
  bool feeds_through_;
  InputPort e_;
  OutputPort u_;
  OutputPort u_unsat_;
  DiscreteState i_, f_, e_prev_;
};

}  // namespace blocksim::blocks
