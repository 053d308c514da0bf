// The settings the PID block (blocks/control/pid.h) and the DiscretePID block
// (blocks/discrete/discrete_pid.h) share: the parallel gains Kp, Ki [1/s], Kd [s],
// the derivative filter bandwidth N [rad/s], the back-calculation gain Kb [1/s], the
// output limits umin < umax (either may be infinite: no limit) and the anti-windup
// method, with one parameter schema and one set of checks for both.
#pragma once

#include "framework/param.h"

namespace blocksim::blocks {

enum class AntiWindup { BackCalculation, Clamping, None };

struct PidSettings {
  // Kp, Ki, Kd, N, Kb, umin, umax, anti_windup, with their units, defaults and checks.
  static ParamSchema& declare_params(ParamSchema& s);
  // ParamError naming umin when umin >= umax.
  explicit PidSettings(const Params& p);

  double kp, ki, kd, n, kb, umin, umax;
  AntiWindup anti_windup;
};

}  // namespace blocksim::blocks
