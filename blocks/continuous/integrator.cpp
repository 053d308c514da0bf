#include "blocks/continuous/integrator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Integrator::declare_params(ParamSchema& s) {
  s.scalar("x0", "-", "0", "initial state, every element")
      .scalar("upper", "-", "inf", "upper limit of the state (inf: none)")
      .allow_infinite()
      .scalar("lower", "-", "-inf", "lower limit of the state (-inf: none)")
      .allow_infinite()
      .integer("width", "1", "number of elements", checks::port_count())
      .text("reset", "none", "external reset: none, rising, falling or either (adds inputs reset and x0)",
            checks::one_of({"none", "rising", "falling", "either"}));
}

Integrator::Integrator(const Params& p) : lower_(p.scalar("lower")), upper_(p.scalar("upper")) {
  const double x0 = p.scalar("x0");
  if (lower_ > upper_) {
    std::ostringstream m;
    m << "parameter 'lower' (" << lower_ << ") is above 'upper' (" << upper_
      << "); swap them or widen the range";
    throw ParamError("lower", m.str());
  }
  if (x0 < lower_ || x0 > upper_) {
    std::ostringstream m;
    m << "parameter 'x0' (" << x0 << ") is outside [lower, upper] = [" << lower_ << ", " << upper_
      << "]; start inside the limits";
    throw ParamError("x0", m.str());
  }
  const int n = p.integer("width");
  u_ = declare_input("u", n);
  y_ = declare_output("y", n, Depends::none());
  // Nominal magnitude for the absolute tolerance: the start value, at least 1.
  x_ = declare_state("x", x0, std::max(1.0, std::abs(x0)), "", n);
  declare_partials();
  if (const std::string& reset = p.text("reset"); reset != "none") {
    resettable_ = true;
    reset_ = declare_input("reset", 1);
    x0_ = declare_input("x0", n);
    reset_zc_ = declare_zero_crossing("reset", 1,
                                      reset == "rising"    ? Crossing::Rising
                                      : reset == "falling" ? Crossing::Falling
                                                           : Crossing::Either);
  }
}

void Integrator::zero_crossings(const Context& c) const { c.zc(reset_zc_) = c.in(reset_); }

void Integrator::on_crossing(const Context& c) const {
  if (!resettable_ || c.crossed(reset_zc_) == 0) return;
  auto x0 = c.in_vec(x0_);
  for (size_t i = 0; i < x0.size(); ++i) c.set_x(x_, std::clamp(x0[i], lower_, upper_), static_cast<int>(i));
}

void Integrator::outputs(const Context& c) const {
  auto x = c.x_vec(x_);
  auto y = c.out_vec(y_);
  // The state may step a little past a limit within one solver step; the output never does.
  for (size_t i = 0; i < x.size(); ++i) y[i] = std::clamp(x[i], lower_, upper_);
}

void Integrator::derivatives(const Context& c) const {
  auto x = c.x_vec(x_);
  auto u = c.in_vec(u_);
  auto dx = c.dx_vec(x_);
  for (size_t i = 0; i < x.size(); ++i) {
    bool held = (x[i] >= upper_ && u[i] > 0) || (x[i] <= lower_ && u[i] < 0);
    dx[i] = held ? 0.0 : u[i];
  }
}

void Integrator::partials(const Context& c, const Partials& p) const {
  auto x = c.x_vec(x_);
  auto u = c.in_vec(u_);
  for (int i = 0, n = static_cast<int>(x.size()); i < n; ++i) {
    p.dy_dx(y_, x_, i, i) = x[i] >= lower_ && x[i] <= upper_ ? 1.0 : 0.0;
    const bool held = (x[i] >= upper_ && u[i] > 0) || (x[i] <= lower_ && u[i] < 0);
    p.df_du(x_, u_, i, i) = held ? 0.0 : 1.0;
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Integrator, "Integrator", "continuous",
                        "y = integral of u from x0, optionally held in [lower, upper]")
