#include "blocks/routing/mux.h"

#include <algorithm>
#include <string>

#include "framework/registry.h"

namespace blocksim::blocks {

void Mux::declare_params(ParamSchema& s) {
  s.integer("inputs", "2", "number of inputs", checks::positive());
}

Mux::Mux(const Params& p) {
  for (int i = 1; i <= p.integer("inputs"); ++i)
    in_.push_back(declare_input("in" + std::to_string(i), Width::inherited()));
  y_ = declare_output("y", Width::total_of_inputs(), Depends::all_inputs());
}

void Mux::outputs(const Context& c) const {
  auto out = c.out_vec(y_).begin();
  for (InputPort in : in_) {
    auto u = c.in_vec(in);
    out = std::copy(u.begin(), u.end(), out);
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Mux, "Mux", "routing",
                        "y = [in1; ...; inN], the inputs concatenated")
