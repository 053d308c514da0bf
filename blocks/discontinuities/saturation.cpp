#include "blocks/discontinuities/saturation.h"

#include <algorithm>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Saturation::declare_params(ParamSchema& s) {
  s.scalar("lower", "-", "-1", "lower limit (-inf: none)")
      .allow_infinite()
      .scalar("upper", "-", "1", "upper limit (inf: none)")
      .allow_infinite();
}

Saturation::Saturation(const Params& p) : lower_(p.scalar("lower")), upper_(p.scalar("upper")) {
  if (lower_ > upper_) {
    std::ostringstream m;
    m << "parameter 'lower' (" << lower_ << ") is above 'upper' (" << upper_ << "); swap them";
    throw ParamError("lower", m.str());
  }
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void Saturation::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = std::clamp(u[i], lower_, upper_);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Saturation, "Saturation", "discontinuities",
                        "y = clamp(u, lower, upper), elementwise")
