#include "blocks/discontinuities/relay.h"

#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Relay::declare_params(ParamSchema& s) {
  s.scalar("on_point", "-", "0.5", "switch on when u rises to this value")
      .scalar("off_point", "-", "-0.5", "switch off when u falls to this value, <= on_point")
      .scalar("on_value", "-", "1", "output while on")
      .scalar("off_value", "-", "0", "output while off");
}

Relay::Relay(const Params& p)
    : on_point_(p.scalar("on_point")),
      off_point_(p.scalar("off_point")),
      on_value_(p.scalar("on_value")),
      off_value_(p.scalar("off_value")) {
  if (off_point_ > on_point_) {
    std::ostringstream m;
    m << "parameter 'off_point' (" << off_point_ << ") is above 'on_point' (" << on_point_
      << "); the hysteresis band is [off_point, on_point]";
    throw ParamError("off_point", m.str());
  }
  u_ = declare_input("u", 1);
  // Feeds through as Simulink's Relay: u is computed before the mode is chosen from it.
  y_ = declare_output("y", 1, Depends::on({u_}));
  switch_ = declare_zero_crossing("switch");
  on_ = declare_mode("on", 0);
}

void Relay::outputs(const Context& c) const { c.out(y_) = c.mode(on_) ? on_value_ : off_value_; }

void Relay::initialize(const Context& c) const { c.set_mode(on_, c.in(u_) >= on_point_ ? 1 : 0); }

void Relay::zero_crossings(const Context& c) const {
  c.zc(switch_) = c.in(u_) - (c.mode(on_) ? off_point_ : on_point_);
}

void Relay::update_modes(const Context& c) const {
  const double u = c.in(u_);
  const int crossed = c.crossed(switch_);
  if (!c.mode(on_) && (u >= on_point_ || crossed > 0)) c.set_mode(on_, 1);
  else if (c.mode(on_) && (u <= off_point_ || crossed < 0)) c.set_mode(on_, 0);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Relay, "Relay", "discontinuities",
                        "on/off with hysteresis: on at u >= on_point, off at u <= off_point")
