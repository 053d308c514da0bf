#include "blocks/continuous/transfer_function.h"

#include <algorithm>
#include <string>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void TransferFunction::declare_params(ParamSchema& s) {
  s.vector("num", "-", std::nullopt, "numerator coefficients, descending powers of s",
           checks::not_empty())
      .vector("den", "-", std::nullopt, "denominator coefficients, descending powers of s",
              checks::not_empty());
}

TransferFunction::TransferFunction(const Params& p) : TransferFunction(p.vector("num"), p.vector("den")) {}

TransferFunction::TransferFunction(std::vector<double> num, const std::vector<double>& den) {
  if (den[0] == 0)
    throw ParamError("den",
                     "parameter 'den' has a leading coefficient of 0; drop the leading "
                     "zeros (coefficients are in descending powers of s)");
  // Leading zeros in num do not raise its degree: [0, 1, 2] is s + 2.
  auto nonzero = std::find_if(num.begin(), num.end(), [](double v) { return v != 0; });
  num.erase(num.begin(), nonzero == num.end() ? num.end() - 1 : nonzero);
  const size_t n = den.size() - 1;
  if (num.size() - 1 > n)
    throw ParamError("num", "transfer function is improper: parameter 'num' has degree " +
                                std::to_string(num.size() - 1) + ", above the degree " +
                                std::to_string(n) +
                                " of 'den'; add poles to 'den' (e.g. a fast "
                                "filter 1/(tau*s + 1)) so deg num <= deg den");
  // b padded to n+1 descending coefficients, everything divided by den[0].
  std::vector<double> b(n + 1, 0.0);
  std::copy(num.begin(), num.end(), b.end() - static_cast<long>(num.size()));
  for (double& v : b) v /= den[0];
  d_ = b[0];
  for (size_t i = 0; i < n; ++i) {
    double a = den[n - i] / den[0];
    a_.push_back(a);
    c_.push_back(b[n - i] - d_ * a);
  }
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, d_ != 0 ? Depends::on({u_}) : Depends::none());
  if (n > 0) x_ = declare_state("x", 0.0, 1.0, "", static_cast<int>(n));
  declare_partials();
}

void TransferFunction::outputs(const Context& c) const {
  double y = d_ != 0 ? d_ * c.in(u_) : 0.0;  // u is not read when it does not feed through
  for (size_t i = 0; i < c_.size(); ++i) y += c_[i] * c.x(x_, static_cast<int>(i));
  c.out(y_) = y;
}

void TransferFunction::derivatives(const Context& c) const {
  const size_t n = a_.size();
  if (n == 0) return;
  double top = c.in(u_);
  for (size_t i = 0; i < n; ++i) top -= a_[i] * c.x(x_, static_cast<int>(i));
  for (size_t i = 0; i + 1 < n; ++i)
    c.dx(x_, static_cast<int>(i)) = c.x(x_, static_cast<int>(i + 1));
  c.dx(x_, static_cast<int>(n - 1)) = top;
}

void TransferFunction::partials(const Context&, const Partials& p) const {
  p.dy_du(y_, u_) = d_;
  const int n = static_cast<int>(a_.size());
  for (int i = 0; i < n; ++i) {
    p.dy_dx(y_, x_, 0, i) = c_[static_cast<size_t>(i)];
    if (i + 1 < n) p.df_dx(x_, x_, i, i + 1) = 1.0;
    p.df_dx(x_, x_, n - 1, i) = -a_[static_cast<size_t>(i)];
  }
  if (n > 0) p.df_du(x_, u_, n - 1) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::TransferFunction, "TransferFunction", "continuous",
                        "y = num(s)/den(s) u, proper, zero initial state")
