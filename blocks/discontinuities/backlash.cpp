#include "blocks/discontinuities/backlash.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Backlash::declare_params(ParamSchema& s) {
  s.scalar("width", "-", "1", "deadband width w: the total play, >= 0", checks::nonnegative())
      .scalar("y0", "-", "0", "initial output (the driven side's position at the start)");
}

Backlash::Backlash(const Params& p) : half_width_(p.scalar("width") / 2), y0_(p.scalar("y0")) {
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, Depends::on({u_}));
  upper_ = declare_zero_crossing("upper");
  lower_ = declare_zero_crossing("lower");
  contact_ = declare_mode("contact", 0);
  past_ = declare_history(y_);
  declare_partials();
}

int Backlash::contact_from(double gap) const { return gap > half_width_ ? 1 : gap < -half_width_ ? -1 : 0; }

void Backlash::outputs(const Context& c) const {
  const int contact = c.mode(contact_);
  c.out(y_) = contact == 0 ? held(c) : c.in(u_) - contact * half_width_;
}

void Backlash::initialize(const Context& c) const { c.set_mode(contact_, contact_from(c.in(u_) - held(c))); }

void Backlash::zero_crossings(const Context& c) const {
  const double gap = c.in(u_) - held(c);
  c.zc(upper_) = gap - half_width_;
  c.zc(lower_) = gap + half_width_;
}

void Backlash::update_modes(const Context& c) const {
  int contact = contact_from(c.in(u_) - held(c));
  // At a located crossing the surface is zero up to rounding: its direction decides.
  if (c.crossed(upper_) > 0) contact = 1;
  else if (c.crossed(lower_) < 0) contact = -1;
  else if (c.crossed(upper_) < 0 || c.crossed(lower_) > 0) contact = 0;
  c.set_mode(contact_, contact);
}

void Backlash::partials(const Context& c, const Partials& p) const {
  p.dy_du(y_, u_) = c.mode(contact_) != 0 ? 1.0 : 0.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Backlash, "Backlash", "discontinuities",
                        "y = clamp(y_prev, u - width/2, u + width/2): held inside the play, dragged at its edges")
