#include "blocks/math/math_function.h"

#include <cmath>
#include <string>

#include "framework/registry.h"

namespace blocksim::blocks {

void MathFunction::declare_params(ParamSchema& s) {
  s.text("function", "exp",
         "one of: " + function_choices(math_functions()) +
             ". Outside its domain, or where it overflows, the run fails (exit 3) naming the block, the function, "
             "the argument and the time; pow(0, 0) = 1 and a negative base to a whole power keep their IEEE values");
}

MathFunction::MathFunction(const Params& p)
    : ElementwiseFunction(find_function(math_functions(), p.text("function"), "function")) {
  const std::string name = function().name;
  quotient_mode_ = name == "mod" || name == "rem";
  truncate_ = name == "rem";
  if (quotient_mode_) {
    low_ = declare_zero_crossing("quotient_low", Width::of(u_));
    high_ = declare_zero_crossing("quotient_high", Width::of(u_));
    q_ = declare_mode("quotient", 0, Width::of(u_));
  }
}

double MathFunction::quotient(double w) const { return truncate_ ? std::trunc(w) : std::floor(w); }

void MathFunction::bounds(int q, double& lo, double& hi) const {
  lo = q;
  hi = q + 1.0;
  if (truncate_ && q < 0) lo = q - 1.0, hi = q;
  if (truncate_ && q == 0) lo = -1.0;
}

void MathFunction::outputs(const Context& c) const {
  if (!quotient_mode_) return ElementwiseFunction::outputs(c);
  auto a = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < a.size(); ++i) {
    const double b = second(c, i);
    y[i] = b == 0 ? NAN : a[i] - c.mode(q_, static_cast<int>(i)) * b;
  }
}

void MathFunction::partials(const Context& c, const Partials& p) const {
  if (!quotient_mode_) return ElementwiseFunction::partials(c, p);
  const bool broadcast = c.in_vec(u2_).size() == 1;
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) {
    p.dy_du(y_, u_, i, i) = 1.0;
    p.dy_du(y_, u2_, i, broadcast ? 0 : i) = -c.mode(q_, i);
  }
}

void MathFunction::zero_crossings(const Context& c) const {
  if (!quotient_mode_) return;  // the other functions are smooth: no surface
  auto a = c.in_vec(u_);
  for (size_t i = 0; i < a.size(); ++i) {
    const int e = static_cast<int>(i);
    double lo = 0, hi = 0;
    bounds(c.mode(q_, e), lo, hi);
    const double b = second(c, i);
    const double w = b == 0 ? 0.0 : a[i] / b;  // no surface to find while dividing by 0
    c.zc(low_, e) = w - lo;
    c.zc(high_, e) = w - hi;
  }
}

void MathFunction::update_modes(const Context& c) const {
  if (!quotient_mode_) return;
  auto a = c.in_vec(u_);
  for (size_t i = 0; i < a.size(); ++i) {
    const int e = static_cast<int>(i);
    const double b = second(c, i);
    if (b == 0) continue;
    const double w = a[i] / b;
    const int d = c.crossed(high_, e) > 0 ? 1 : c.crossed(low_, e) < 0 ? -1 : 0;
    int q = c.mode(q_, e);
    double lo = 0, hi = 0;
    bounds(q, lo, hi);
    if (d != 0) q = static_cast<int>(quotient(std::round(w) + 0.5 * d));
    else if (w < lo || w > hi) q = static_cast<int>(quotient(w));
    c.set_mode(q_, q, e);
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::MathFunction, "MathFunction", "math",
                        "y = exp, log, log10, sqrt, square, reciprocal of u, or pow, hypot, mod, rem of (u1, u2)")
