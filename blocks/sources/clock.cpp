#include "blocks/sources/clock.h"

#include "framework/registry.h"

namespace blocksim::blocks {

Clock::Clock(const Params&) { y_ = declare_output("y", 1, Depends::none(), "s"); }

void Clock::outputs(const Context& c) const { c.out(y_) = c.time(); }

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Clock, "Clock", "sources", "y = t")
