#include "blocks/sources/constant.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::blocks {

void Constant::declare_params(ParamSchema& s) {
  s.vector("value", "-", "1", "the output; its length sets the output width", checks::not_empty());
}

Constant::Constant(const Params& p) : value_(p.vector("value")) {
  y_ = declare_output("y", static_cast<int>(value_.size()), Depends::none());
  // Never changes: a discrete block may read it without a rate transition.
  declare_sample_time(SampleTime::constant());
}

void Constant::outputs(const Context& c) const {
  std::copy(value_.begin(), value_.end(), c.out_vec(y_).begin());
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Constant, "Constant", "sources",
                        "y = value, a constant vector")
