#include "models/pneumatic/proportional_valve.h"

#include <algorithm>
#include <cmath>

#include "framework/registry.h"

namespace blocksim::pneumatic {

void ProportionalValve::declare_params(ParamSchema& s) {
  s.scalar("Cv", "m/V", "3.158e-4", "spool displacement per volt at steady state", checks::positive())
      .scalar("umax", "V", "10", "control voltage saturation", checks::positive())
      .scalar("wn", "rad/s", "2*pi*100", "spool natural frequency (about the valve's -3 dB bandwidth)",
              checks::positive())
      .scalar("zeta", "-", "0.7", "spool damping ratio", checks::positive());
}

ProportionalValve::ProportionalValve(const Params& p)
    : cv_(p.scalar("Cv")), umax_(p.scalar("umax")), wn_(p.scalar("wn")), zeta_(p.scalar("zeta")) {
  u_ = declare_input("u", 1, "V");
  x_out_ = declare_output("X", 1, Depends::none(), "m");
  s_out_ = declare_output("s", 1, Depends::none(), "-");
  // A spool travels Cv*umax (3 mm); its speed wn times that.
  x_ = declare_state("X", 0.0, cv_ * umax_, "m");
  xd_ = declare_state("Xd", 0.0, cv_ * umax_ * wn_, "m/s");
  declare_partials();
}

void ProportionalValve::outputs(const Context& c) const {
  c.out(x_out_) = c.x(x_);
  c.out(s_out_) = c.x(x_) / (cv_ * umax_);
}

void ProportionalValve::derivatives(const Context& c) const {
  const double uc = std::clamp(c.in(u_), -umax_, umax_);
  c.dx(x_) = c.x(xd_);
  c.dx(xd_) = wn_ * wn_ * (cv_ * uc - c.x(x_)) - 2 * zeta_ * wn_ * c.x(xd_);
}

void ProportionalValve::partials(const Context& c, const Partials& p) const {
  p.dy_dx(x_out_, x_) = 1.0;
  p.dy_dx(s_out_, x_) = 1.0 / (cv_ * umax_);
  p.df_dx(x_, xd_) = 1.0;
  p.df_dx(xd_, x_) = -wn_ * wn_;
  p.df_dx(xd_, xd_) = -2 * zeta_ * wn_;
  p.df_du(xd_, u_) = std::abs(c.in(u_)) <= umax_ ? wn_ * wn_ * cv_ : 0.0;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::ProportionalValve, "ProportionalValve", "pneumatic",
                        "proportional valve spool: second-order dynamics (wn, zeta) from voltage to position")
