#include "blocks/math/dot_product.h"

#include "framework/registry.h"

namespace blocksim::blocks {

DotProduct::DotProduct(const Params&) {
  u1_ = declare_input("u1", Width::inherited());
  u2_ = declare_input("u2", Width::inherited());
  y_ = declare_output("y", 1, Depends::on({u1_, u2_}));
  declare_partials();
}

std::string DotProduct::check_widths(std::span<const int> w) const {
  if (w[0] == w[1]) return "";
  return "inputs 'u1' and 'u2' must have the same width, got " + std::to_string(w[0]) + " and " +
         std::to_string(w[1]);
}

void DotProduct::outputs(const Context& c) const {
  auto a = c.in_vec(u1_);
  auto b = c.in_vec(u2_);
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  c.out(y_) = s;
}

void DotProduct::partials(const Context& c, const Partials& p) const {
  auto a = c.in_vec(u1_);
  auto b = c.in_vec(u2_);
  for (size_t i = 0; i < a.size(); ++i) {
    p.dy_du(y_, u1_, 0, static_cast<int>(i)) = b[i];
    p.dy_du(y_, u2_, 0, static_cast<int>(i)) = a[i];
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DotProduct, "DotProduct", "math", "y = sum of u1[i]*u2[i]")
