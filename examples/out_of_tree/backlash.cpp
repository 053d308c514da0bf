#include "backlash.h"

#include "framework/registry.h"

namespace backlash {

using blocksim::Context;

void Backlash::declare_params(blocksim::ParamSchema& s) {
  s.scalar("width", "-", "0.1", "total play between the two sides, >= 0", blocksim::checks::nonnegative())
      .scalar("T", "s", "1e-3", "contact time constant (damping over stiffness), > 0", blocksim::checks::positive())
      .scalar("y0", "-", "0", "initial position of the driven side");
}

Backlash::Backlash(const blocksim::Params& p)
    : half_width_(p.scalar("width") / 2), time_constant_(p.scalar("T")) {
  u_ = declare_input("u", 1);
  // y is the state: no direct feedthrough, so a loop through Backlash is not algebraic.
  y_ = declare_output("y", 1, blocksim::Depends::none());
  position_ = declare_state("y", p.scalar("y0"), 1.0);
  upper_ = declare_zero_crossing("upper");
  lower_ = declare_zero_crossing("lower");
  contact_ = declare_mode("contact", 0);
  declare_partials();
}

int Backlash::contact_from(double gap) const { return gap > half_width_ ? 1 : gap < -half_width_ ? -1 : 0; }

void Backlash::outputs(const Context& c) const { c.out(y_) = c.x(position_); }

void Backlash::derivatives(const Context& c) const {
  const double gap = c.in(u_) - c.x(position_);
  const int contact = c.mode(contact_);
  c.dx(position_) = contact == 0 ? 0.0 : (gap - contact * half_width_) / time_constant_;
}

void Backlash::initialize(const Context& c) const { c.set_mode(contact_, contact_from(c.in(u_) - c.x(position_))); }

void Backlash::zero_crossings(const Context& c) const {
  const double gap = c.in(u_) - c.x(position_);
  c.zc(upper_) = gap - half_width_;
  c.zc(lower_) = gap + half_width_;
}

void Backlash::update_modes(const Context& c) const {
  int contact = contact_from(c.in(u_) - c.x(position_));
  // At a located crossing the surface is zero up to rounding: its direction decides.
  if (c.crossed(upper_) > 0) contact = 1;
  else if (c.crossed(lower_) < 0) contact = -1;
  else if (c.crossed(upper_) < 0 || c.crossed(lower_) > 0) contact = 0;
  c.set_mode(contact_, contact);
}

void Backlash::partials(const Context& c, const blocksim::Partials& p) const {
  const double in_contact = c.mode(contact_) != 0 ? 1.0 : 0.0;
  p.dy_dx(y_, position_) = 1;
  p.df_du(position_, u_) = in_contact / time_constant_;
  p.df_dx(position_, position_) = -in_contact / time_constant_;
}

}  // namespace backlash

BLOCKSIM_REGISTER_BLOCK(backlash::Backlash, "ExampleBacklash", "mechanics",
                        "play of width w with a contact time constant: T dy/dt = DZ(u - y) (the built-in Backlash is the ideal one)")
