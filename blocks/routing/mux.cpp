#include "blocks/routing/mux.h"

#include <algorithm>
#include <string>

#include "framework/registry.h"

namespace blocksim::blocks {

void Mux::declare_params(ParamSchema& s) {
  s.integer("inputs", "2", "number of inputs", checks::port_count())
      .sets_port_count("inputs");
}

Mux::Mux(const Params& p) {
  for (int i = 1; i <= p.integer("inputs"); ++i)
    in_.push_back(declare_input("in" + std::to_string(i), Width::inherited()));
  y_ = declare_output("y", Width::total_of_inputs(), Depends::all_inputs());
  declare_partials();
}

void Mux::outputs(const Context& c) const {
  auto out = c.out_vec(y_).begin();
  for (InputPort in : in_) {
    auto u = c.in_vec(in);
    out = std::copy(u.begin(), u.end(), out);
  }
}

// y is the inputs one after another: an identity block per input.
void Mux::partials(const Context& c, const Partials& p) const {
  int row = 0;
  for (InputPort in : in_)
    for (int j = 0, n = static_cast<int>(c.in_vec(in).size()); j < n; ++j) p.dy_du(y_, in, row++, j) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Mux, "Mux", "routing",
                        "y = [in1; ...; inN], the inputs concatenated")
