#include "blocks/discontinuities/dead_zone.h"

#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DeadZone::declare_params(ParamSchema& s) {
  s.scalar("start", "-", "-0.5", "lower edge of the dead band")
      .scalar("end", "-", "0.5", "upper edge of the dead band");
}

DeadZone::DeadZone(const Params& p) : start_(p.scalar("start")), end_(p.scalar("end")) {
  if (start_ > end_) {
    std::ostringstream m;
    m << "parameter 'start' (" << start_ << ") is above 'end' (" << end_ << "); swap them";
    throw ParamError("start", m.str());
  }
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void DeadZone::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i)
    y[i] = u[i] > end_ ? u[i] - end_ : u[i] < start_ ? u[i] - start_ : 0.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DeadZone, "DeadZone", "discontinuities",
                        "y = 0 in [start, end], else u minus the nearer edge")
