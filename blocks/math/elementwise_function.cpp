#include "blocks/math/elementwise_function.h"

#include <cmath>
#include <sstream>

namespace blocksim::blocks {

ElementwiseFunction::ElementwiseFunction(const ScalarFunction& f) : f_(f) {
  if (binary()) {
    u_ = declare_input("u1", Width::inherited());
    u2_ = declare_input("u2", Width::inherited());
    y_ = declare_output("y", Width::of(u_), Depends::on({u_, u2_}));
  } else {
    u_ = declare_input("u", Width::inherited());
    y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  }
  declare_partials();
}

std::string ElementwiseFunction::check_widths(std::span<const int> w) const {
  if (!binary() || w[1] == 1 || w[1] == w[0]) return "";
  return "input 'u2' must be scalar or as wide as 'u1' (" + std::to_string(w[0]) + "), got width " +
         std::to_string(w[1]);
}

std::string ElementwiseFunction::why_not_finite(const Context& c, OutputPort, int element) const {
  const auto i = static_cast<size_t>(element);
  const double a = c.in_vec(u_)[i];
  const double b = binary() ? second(c, i) : 0.0;
  std::ostringstream s;
  s.precision(10);
  s << f_.name << " of " << (binary() ? "u1 = " : "u = ") << a;
  if (binary()) s << ", u2 = " << b;
  if (!std::isfinite(a) || !std::isfinite(b)) s << ": the input is not finite";
  else if (std::string(f_.domain).rfind("any", 0) == 0) s << ": the result overflows";
  else s << " is outside its domain " << f_.domain;
  return s.str();
}

void ElementwiseFunction::outputs(const Context& c) const {
  auto a = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < a.size(); ++i) y[i] = f_.value(a[i], binary() ? second(c, i) : 0.0);
}

void ElementwiseFunction::partials(const Context& c, const Partials& p) const {
  auto a = c.in_vec(u_);
  auto y = c.out_vec(y_);
  const bool broadcast = binary() && c.in_vec(u2_).size() == 1;
  for (size_t i = 0; i < a.size(); ++i) {
    double da = 0, db = 0;
    f_.partials(a[i], binary() ? second(c, i) : 0.0, y[i], da, db);
    const int e = static_cast<int>(i);
    p.dy_du(y_, u_, e, e) = da;
    if (binary()) p.dy_du(y_, u2_, e, broadcast ? 0 : e) += db;
  }
}

}  // namespace blocksim::blocks
