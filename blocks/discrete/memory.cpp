#include "blocks/discrete/memory.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Memory::declare_params(ParamSchema& s) {
  s.scalar("x0", "-", "0", "output until the first step after the start, every element");
}

Memory::Memory(const Params& p) : x0_(p.scalar("x0")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::none());
  past_ = declare_history(u_, 0.0);
  declare_partials();
}

void Memory::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < y.size(); ++i) y[i] = previous_step(c, past_, x0_, static_cast<int>(i));
}

void Memory::partials(const Context&, const Partials&) const {}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Memory, "Memory", "discrete",
                        "y = u at the previous major step (solver step or sample hit), x0 at the start")
