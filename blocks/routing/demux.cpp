#include "blocks/routing/demux.h"

#include <string>

#include "framework/registry.h"

namespace blocksim::blocks {

void Demux::declare_params(ParamSchema& s) {
  s.integer("outputs", "2", "number of outputs, the width of u", checks::port_count())
      .sets_port_count("outputs");
}

Demux::Demux(const Params& p) {
  const int n = p.integer("outputs");
  u_ = declare_input("u", n);
  for (int i = 1; i <= n; ++i)
    y_.push_back(declare_output("y" + std::to_string(i), 1, Depends::on({u_})));
  declare_partials();
}

void Demux::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t k = 0; k < y_.size(); ++k) c.out(y_[k]) = u[k];
}

void Demux::partials(const Context&, const Partials& p) const {
  for (size_t k = 0; k < y_.size(); ++k) p.dy_du(y_[k], u_, 0, static_cast<int>(k)) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Demux, "Demux", "routing", "y1..yN = the elements of u")
