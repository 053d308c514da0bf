#include "blocks/control/pid_settings.h"

#include <sstream>

#include "framework/error.h"

namespace blocksim::blocks {

ParamSchema& PidSettings::declare_params(ParamSchema& s) {
  return s.scalar("Kp", "-", std::nullopt, "proportional gain, units of u per unit of e")
      .scalar("Ki", "1/s", std::nullopt, "integral gain, units of u per (unit of e * s)")
      .scalar("Kd", "s", std::nullopt, "derivative gain, units of u per (unit of e / s)")
      .scalar("N", "rad/s", "100", "derivative filter bandwidth", checks::positive())
      .scalar("Kb", "1/s", "1", "back-calculation gain (anti_windup = back-calculation)", checks::nonnegative())
      .scalar("umin", "-", "-inf", "lower output limit: u = clamp(u_pre, umin, umax), u_unsat = u_pre (-inf: none)")
      .allow_infinite()
      .scalar("umax", "-", "inf", "upper output limit (inf: none)")
      .allow_infinite()
      .text("anti_windup", "back-calculation",
            "while u is limited: back-calculation (dI/dt = Ki e + Kb (u - u_pre), I bleeds back at "
            "rate Kb), clamping (dI/dt = 0 while u_pre is beyond a limit and Ki e pushes further "
            "out) or none (I keeps integrating: windup)",
            checks::one_of({"back-calculation", "clamping", "none"}));
}

PidSettings::PidSettings(const Params& p)
    : kp(p.scalar("Kp")),
      ki(p.scalar("Ki")),
      kd(p.scalar("Kd")),
      n(p.scalar("N")),
      kb(p.scalar("Kb")),
      umin(p.scalar("umin")),
      umax(p.scalar("umax")) {
  if (!(umin < umax)) {
    std::ostringstream m;
    m << "parameter 'umin' (" << umin << ") must be below 'umax' (" << umax
      << "); swap them, or leave both out for no limit";
    throw ParamError("umin", m.str());
  }
  const std::string& aw = p.text("anti_windup");
  anti_windup = aw == "back-calculation" ? AntiWindup::BackCalculation
                : aw == "clamping"       ? AntiWindup::Clamping
                                         : AntiWindup::None;
}

}  // namespace blocksim::blocks
