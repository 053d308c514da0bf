#include "blocks/math/polynomial.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Polynomial::declare_params(ParamSchema& s) {
  s.vector("coefficients", "-", "1, 0", "coefficients in descending powers of u", checks::not_empty());
}

Polynomial::Polynomial(const Params& p) : coefficients_(p.vector("coefficients")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  declare_partials();
}

void Polynomial::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) {
    double v = 0;
    for (double k : coefficients_) v = v * u[i] + k;
    y[i] = v;
  }
}

void Polynomial::partials(const Context& c, const Partials& p) const {
  auto u = c.in_vec(u_);
  const size_t n = coefficients_.size();
  for (size_t i = 0; i < u.size(); ++i) {
    double d = 0;  // Horner on the derivative's coefficients (n-1-j) c_j
    for (size_t j = 0; j + 1 < n; ++j) d = d * u[i] + static_cast<double>(n - 1 - j) * coefficients_[j];
    p.dy_du(y_, u_, static_cast<int>(i), static_cast<int>(i)) = d;
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Polynomial, "Polynomial", "math",
                        "y = c0 u^n + ... + cn (descending powers, elementwise)")
