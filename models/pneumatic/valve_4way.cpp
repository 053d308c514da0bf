#include "models/pneumatic/valve_4way.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/registry.h"

namespace blocksim::pneumatic {

ValveOpening valve_4way_opening(double u, double Cv, double umax) {
  return valve_4way_opening(u, Cv, umax, (u > 0) - (u < 0));
}

ValveOpening valve_4way_opening(double u, double Cv, double umax, int direction) {
  const double uc = std::clamp(u, -umax, umax);
  const double X = Cv * uc;
  const double Av = X * X * std::numbers::pi / 4.0;
  const double fwd = direction > 0 ? Av : 0.0;
  const double rev = direction < 0 ? Av : 0.0;
  return {X, Av, fwd, rev, rev, fwd};
}

void Valve4Way::declare_params(ParamSchema& s) {
  s.scalar("Cv", "m/V", "3.158e-4", "spool displacement per volt (Av(10 V) = 7.83e-6 m^2)",
           checks::positive());
  s.scalar("umax", "V", "10", "control voltage saturation, |u| <= umax", checks::positive());
}

Valve4Way::Valve4Way(const Params& p) : Cv_(p.scalar("Cv")), umax_(p.scalar("umax")) {
  u_ = declare_input("u", 1, "V");
  const Depends on_u = Depends::on({u_});
  X_ = declare_output("X", 1, on_u, "m");
  Av_ = declare_output("Av", 1, on_u, "m^2");
  PA_ = declare_output("area_PA", 1, on_u, "m^2");
  AE_ = declare_output("area_AE", 1, on_u, "m^2");
  PB_ = declare_output("area_PB", 1, on_u, "m^2");
  BE_ = declare_output("area_BE", 1, on_u, "m^2");
  sign_change_ = declare_zero_crossing("u=0");
  direction_ = declare_mode("direction", 0);
  declare_partials();
}

void Valve4Way::zero_crossings(const Context& c) const { c.zc(sign_change_) = c.in(u_); }

void Valve4Way::update_modes(const Context& c) const {
  const double u = c.in(u_);
  const int crossed = c.crossed(sign_change_);
  c.set_mode(direction_, crossed != 0 ? crossed : (u > 0) - (u < 0));
}

void Valve4Way::outputs(const Context& c) const {
  const ValveOpening o = valve_4way_opening(c.in(u_), Cv_, umax_, c.mode(direction_));
  c.out(X_) = o.X;
  c.out(Av_) = o.Av;
  c.out(PA_) = o.area_PA;
  c.out(AE_) = o.area_AE;
  c.out(PB_) = o.area_PB;
  c.out(BE_) = o.area_BE;
}

void Valve4Way::partials(const Context& c, const Partials& p) const {
  const double u = c.in(u_);
  const double s = u >= -umax_ && u <= umax_ ? 1.0 : 0.0;
  const double X = Cv_ * std::clamp(u, -umax_, umax_);
  const double dAv = std::numbers::pi / 2.0 * Cv_ * X * s;
  const int direction = c.mode(direction_);
  p.dy_du(X_, u_) = Cv_ * s;
  p.dy_du(Av_, u_) = dAv;
  p.dy_du(PA_, u_) = direction > 0 ? dAv : 0.0;
  p.dy_du(BE_, u_) = direction > 0 ? dAv : 0.0;
  p.dy_du(PB_, u_) = direction < 0 ? dAv : 0.0;
  p.dy_du(AE_, u_) = direction < 0 ? dAv : 0.0;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::Valve4Way, "Valve4Way", "pneumatic",
                        "Zero-lapped 4-way proportional valve: voltage to spool and path areas")
