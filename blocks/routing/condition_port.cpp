#include "blocks/routing/condition_port.h"

#include "framework/registry.h"

namespace blocksim::blocks {

ConditionPort::ConditionPort(const Params&) {
  u_ = declare_input("u", Width::inherited());
  sign_ = declare_zero_crossing("u", 1, Crossing::Either);
  level_ = declare_mode("level", 0);
}

void ConditionPort::zero_crossings(const Context& c) const { c.zc(sign_) = c.in(u_); }

// Idempotent, as update_modes must be: the level is a function of u and, at u = 0
// exactly (a root the solver returns on the surface itself), of the crossing there.
void ConditionPort::update_modes(const Context& c) const {
  const double u = c.in(u_);
  const int level = u > 0 ? 1 : u < 0 ? 0 : c.crossed(sign_) > 0 ? 1 : 0;
  c.set_mode(level_, level);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::EnablePort, "EnablePort", "routing",
                        "the enable input of an enabled subsystem (made by <subsystem enable=\"SIGNAL\">): level = u > 0")
BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::TriggerPort, "TriggerPort", "routing",
                        "the trigger input of a triggered subsystem (made by <subsystem trigger=\"SIGNAL\">): runs it at "
                        "level changes of u > 0")
