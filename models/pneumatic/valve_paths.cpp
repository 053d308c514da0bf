#include "models/pneumatic/valve_paths.h"

#include "framework/registry.h"

namespace blocksim::pneumatic {

ValvePaths::ValvePaths(const Params&) {
  a_ = declare_input("A", 1, "m^2");
  pa_ = declare_output("area_PA", 1, Depends::on({a_}), "m^2");
  ae_ = declare_output("area_AE", 1, Depends::on({a_}), "m^2");
  pb_ = declare_output("area_PB", 1, Depends::on({a_}), "m^2");
  be_ = declare_output("area_BE", 1, Depends::on({a_}), "m^2");
  sign_change_ = declare_zero_crossing("A=0");
  direction_ = declare_mode("direction", 0);
  declare_partials();
}

void ValvePaths::outputs(const Context& c) const {
  const int d = c.mode(direction_);
  // The mode's formula, continued a little past 0 until the crossing is located, is
  // clamped at 0: a closed path never has a negative area.
  const double a = c.in(a_) * d;
  const double open = a > 0 ? a : 0.0;
  c.out(pa_) = d > 0 ? open : 0.0;
  c.out(be_) = d > 0 ? open : 0.0;
  c.out(pb_) = d < 0 ? open : 0.0;
  c.out(ae_) = d < 0 ? open : 0.0;
}

void ValvePaths::partials(const Context& c, const Partials& p) const {
  const int d = c.mode(direction_);
  if (d == 0 || c.in(a_) * d <= 0) return;
  const double slope = d;
  p.dy_du(d > 0 ? pa_ : pb_, a_) = slope;
  p.dy_du(d > 0 ? be_ : ae_, a_) = slope;
}

void ValvePaths::zero_crossings(const Context& c) const { c.zc(sign_change_) = c.in(a_); }

void ValvePaths::update_modes(const Context& c) const {
  const double a = c.in(a_);
  const int crossed = c.crossed(sign_change_);
  c.set_mode(direction_, crossed != 0 ? crossed : a > 0 ? 1 : a < 0 ? -1 : c.mode(direction_));
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::ValvePaths, "ValvePaths", "pneumatic",
                        "5/3 valve: the four path areas from the signed metering area")
