#include "blocks/continuous/derivative.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Derivative::declare_params(ParamSchema& s) {
  s.scalar("N", "rad/s", "100", "filter bandwidth: derivatives of slower signals pass",
           checks::positive());
}

Derivative::Derivative(const Params& p) : n_(p.scalar("N")) {
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, Depends::on({u_}));
  f_ = declare_state("F", 0.0, 1.0);
}

void Derivative::outputs(const Context& c) const { c.out(y_) = n_ * (c.in(u_)-c.x(f_)); }

void Derivative::derivatives(const Context& c) const { c.dx(f_) = n_ * (c.in(u_)-c.x(f_)); }

void Derivative::initialize(const Context& c) const { c.set_x(f_, c.in(u_)); }

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Derivative, "Derivative", "continuous",
                        "y = N*s/(s+N) u, a filtered derivative starting at 0")
