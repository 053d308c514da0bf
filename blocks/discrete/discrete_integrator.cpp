#include "blocks/discrete/discrete_integrator.h"

#include <algorithm>
#include <sstream>

#include "blocks/discrete/sample_time_params.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DiscreteIntegrator::declare_params(ParamSchema& s) {
  s.scalar("K", "-", "1", "gain: y accumulates K*Ts*u per hit")
      .scalar("x0", "-", "0", "initial state, every element")
      .text("method", "forward-euler", "forward-euler, backward-euler or trapezoidal",
            checks::one_of({"forward-euler", "backward-euler", "trapezoidal"}))
      .scalar("upper", "-", "inf", "upper limit (inf: none)")
      .allow_infinite()
      .scalar("lower", "-", "-inf", "lower limit (-inf: none)")
      .allow_infinite();
  declare_sample_time_params(s);
}

DiscreteIntegrator::DiscreteIntegrator(const Params& p)
    : gain_(p.scalar("K") * p.scalar("Ts")), lower_(p.scalar("lower")), upper_(p.scalar("upper")) {
  if (lower_ > upper_) {
    std::ostringstream m;
    m << "parameter 'lower' (" << lower_ << ") is above 'upper' (" << upper_ << "); swap them";
    throw ParamError("lower", m.str());
  }
  const std::string& method = p.text("method");
  method_ = method == "forward-euler"    ? Method::ForwardEuler
            : method == "backward-euler" ? Method::BackwardEuler
                                         : Method::Trapezoidal;
  declare_sample_time(sample_time_from(p));
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), method_ == Method::ForwardEuler ? Depends::none() : Depends::on({u_}));
  x_ = declare_discrete_state("x", std::clamp(p.scalar("x0"), lower_, upper_), Width::of(u_));
}

void DiscreteIntegrator::outputs(const Context& c) const {
  auto x = c.xd_vec(x_);
  auto y = c.out_vec(y_);
  if (method_ == Method::ForwardEuler) {  // u is not read: it may not be computed yet
    std::copy(x.begin(), x.end(), y.begin());
    return;
  }
  auto u = c.in_vec(u_);
  const double w = method_ == Method::BackwardEuler ? gain_ : 0.5 * gain_;
  for (size_t i = 0; i < x.size(); ++i) y[i] = std::clamp(x[i] + w * u[i], lower_, upper_);
}

void DiscreteIntegrator::update(const Context& c) const {
  auto x = c.xd_vec(x_);
  auto u = c.in_vec(u_);
  auto next = c.xd_next(x_);
  for (size_t i = 0; i < x.size(); ++i) {
    double v = 0;
    switch (method_) {
      case Method::ForwardEuler: v = x[i] + gain_ * u[i]; break;
      case Method::BackwardEuler: v = x[i] + gain_ * u[i]; break;
      case Method::Trapezoidal: v = std::clamp(x[i] + 0.5 * gain_ * u[i], lower_, upper_) + 0.5 * gain_ * u[i]; break;
    }
    next[i] = std::clamp(v, lower_, upper_);
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DiscreteIntegrator, "DiscreteIntegrator", "discrete",
                        "y accumulates K*Ts*u per sample hit (forward/backward Euler, trapezoidal)")
