#include "blocks/discontinuities/quantizer.h"

#include <cmath>

#include "framework/registry.h"

namespace blocksim::blocks {

void Quantizer::declare_params(ParamSchema& s) {
  s.scalar("q", "-", "0.5", "quantization interval", checks::positive());
}

Quantizer::Quantizer(const Params& p) : q_(p.scalar("q")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  down_ = declare_zero_crossing("down", Width::of(u_));
  up_ = declare_zero_crossing("up", Width::of(u_));
  level_ = declare_mode("level", 0, Width::of(u_));
  declare_partials();
}

int Quantizer::next_level(double u, double q, int current, int crossed_down, int crossed_up) {
  const double w = u / q;
  const int d = crossed_up > 0 || crossed_down > 0 ? 1 : crossed_up < 0 || crossed_down < 0 ? -1 : 0;
  if (d != 0) {
    const int j = static_cast<int>(std::floor(w));  // the boundary is (j + 1/2) q
    return d > 0 ? j + 1 : j;
  }
  if (w < current - 0.5 || w > current + 0.5) return static_cast<int>(std::round(w));
  return current;
}

void Quantizer::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < y.size(); ++i) y[i] = q_ * c.mode(level_, static_cast<int>(i));
}

void Quantizer::partials(const Context&, const Partials&) const {}  // all zero

void Quantizer::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    const int k = c.mode(level_, e);
    c.zc(down_, e) = u[i] - (k - 0.5) * q_;
    c.zc(up_, e) = u[i] - (k + 0.5) * q_;
  }
}

void Quantizer::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    c.set_mode(level_, next_level(u[i], q_, c.mode(level_, e), c.crossed(down_, e), c.crossed(up_, e)), e);
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Quantizer, "Quantizer", "discontinuities",
                        "y = q round(u/q), elementwise, each level change a located event")
