#include "blocks/continuous/second_order_integrator.h"

#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void SecondOrderIntegrator::declare_params(ParamSchema& s) {
  s.scalar("x0", "-", "0", "initial x")
      .scalar("v0", "-", "0", "initial v = dx/dt")
      .scalar("lower", "-", "-inf", "lower limit of x (-inf: none)")
      .allow_infinite()
      .scalar("upper", "-", "inf", "upper limit of x (inf: none)")
      .allow_infinite();
}

SecondOrderIntegrator::SecondOrderIntegrator(const Params& p)
    : lower_(p.scalar("lower")), upper_(p.scalar("upper")) {
  const double x0 = p.scalar("x0");
  if (!(lower_ < upper_)) {
    std::ostringstream m;
    m << "parameter 'lower' (" << lower_ << ") must be below 'upper' (" << upper_ << ")";
    throw ParamError("lower", m.str());
  }
  if (x0 < lower_ || x0 > upper_) {
    std::ostringstream m;
    m << "parameter 'x0' (" << x0 << ") is outside [lower, upper] = [" << lower_ << ", " << upper_ << "]";
    throw ParamError("x0", m.str());
  }
  u_ = declare_input("u", 1);
  x_out_ = declare_output("x", 1, Depends::none());
  v_out_ = declare_output("v", 1, Depends::none());
  x_ = declare_state("x", x0, 1.0);
  v_ = declare_state("v", p.scalar("v0"), 1.0);
  lower_zc_ = declare_zero_crossing("lower", 1, Crossing::Falling);
  upper_zc_ = declare_zero_crossing("upper", 1, Crossing::Rising);
  release_ = declare_zero_crossing("release", 1, Crossing::Falling);
  limit_ = declare_mode("limit", 0);
  declare_partials();
}

void SecondOrderIntegrator::outputs(const Context& c) const {
  c.out(x_out_) = c.x(x_);
  c.out(v_out_) = c.x(v_);
}

void SecondOrderIntegrator::derivatives(const Context& c) const {
  const bool free = c.mode(limit_) == 0;
  c.dx(x_) = free ? c.x(v_) : 0.0;
  c.dx(v_) = free ? c.in(u_) : 0.0;
}

void SecondOrderIntegrator::partials(const Context& c, const Partials& p) const {
  p.dy_dx(x_out_, x_) = 1.0;
  p.dy_dx(v_out_, v_) = 1.0;
  if (c.mode(limit_) != 0) return;
  p.df_dx(x_, v_) = 1.0;
  p.df_du(v_, u_) = 1.0;
}

// Starting on a limit with the input pushing into it: held from the start.
void SecondOrderIntegrator::initialize(const Context& c) const {
  const double x = c.x(x_), u = c.in(u_), v = c.x(v_);
  if (x >= upper_ && (v > 0 || (v == 0 && u > 0))) c.set_mode(limit_, 1);
  else if (x <= lower_ && (v < 0 || (v == 0 && u < 0))) c.set_mode(limit_, -1);
}

void SecondOrderIntegrator::zero_crossings(const Context& c) const {
  // An infinite limit is never reached: a constant keeps the solver's search finite.
  c.zc(lower_zc_) = std::isinf(lower_) ? 1.0 : c.x(x_) - lower_;
  c.zc(upper_zc_) = std::isinf(upper_) ? -1.0 : c.x(x_) - upper_;
  // Only while held: the input pushing into the limit is positive, turning away crosses 0.
  const int m = c.mode(limit_);
  c.zc(release_) = m == 0 ? 1.0 : m * c.in(u_);
}

// Arriving at a limit is a plastic stop whatever the input does next; the modes are
// settled again after this, with v = 0.
void SecondOrderIntegrator::on_crossing(const Context& c) const {
  if (c.crossed(upper_zc_) > 0) {
    c.set_x(x_, upper_);
    c.set_x(v_, 0.0);
  } else if (c.crossed(lower_zc_) < 0) {
    c.set_x(x_, lower_);
    c.set_x(v_, 0.0);
  }
}

void SecondOrderIntegrator::update_modes(const Context& c) const {
  const double x = c.x(x_), u = c.in(u_);
  const int m = c.mode(limit_);
  // Held: released when the input turns away (u crossing 0, or already beyond it).
  if (m > 0 && (c.crossed(release_) < 0 || u < 0)) c.set_mode(limit_, 0);
  else if (m < 0 && (c.crossed(release_) < 0 || u > 0)) c.set_mode(limit_, 0);
  // Free: held on arriving at a limit while pushing into it (v is 0 after the stop).
  else if (m == 0 && (c.crossed(upper_zc_) > 0 || x > upper_) && u >= 0) c.set_mode(limit_, 1);
  else if (m == 0 && (c.crossed(lower_zc_) < 0 || x < lower_) && u <= 0) c.set_mode(limit_, -1);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::SecondOrderIntegrator, "SecondOrderIntegrator", "continuous",
                        "x'' = u with x held between limits (v reset to 0 there)")
