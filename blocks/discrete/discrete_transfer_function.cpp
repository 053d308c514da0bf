#include "blocks/discrete/discrete_transfer_function.h"

#include <algorithm>
#include <string>

#include "blocks/discrete/sample_time_params.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DiscreteTransferFunction::declare_params(ParamSchema& s) {
  s.vector("num", "-", std::nullopt, "numerator coefficients, descending powers of z", checks::not_empty())
      .vector("den", "-", std::nullopt, "denominator coefficients, descending powers of z", checks::not_empty());
  declare_sample_time_params(s);
}

DiscreteTransferFunction::DiscreteTransferFunction(const Params& p) {
  std::vector<double> num = p.vector("num");
  const std::vector<double>& den = p.vector("den");
  if (den[0] == 0)
    throw ParamError("den", "parameter 'den' has a leading coefficient of 0; drop the leading zeros "
                            "(coefficients are in descending powers of z)");
  auto nonzero = std::find_if(num.begin(), num.end(), [](double v) { return v != 0; });
  num.erase(num.begin(), nonzero == num.end() ? num.end() - 1 : nonzero);
  const size_t n = den.size() - 1;
  if (num.size() - 1 > n)
    throw ParamError("num", "transfer function is not causal: parameter 'num' has degree " +
                                std::to_string(num.size() - 1) + ", above the degree " + std::to_string(n) +
                                " of 'den'; the output would depend on future inputs");
  b_.assign(n + 1, 0.0);
  std::copy(num.begin(), num.end(), b_.end() - static_cast<long>(num.size()));
  for (double& v : b_) v /= den[0];
  for (size_t i = 1; i <= n; ++i) a_.push_back(den[i] / den[0]);
  declare_sample_time(sample_time_from(p));
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, b_[0] != 0 ? Depends::on({u_}) : Depends::none());
  if (n > 0) w_ = declare_discrete_state("w", 0.0, static_cast<int>(n));
}

double DiscreteTransferFunction::w_now(const Context& c) const {
  double w = c.in(u_);
  for (size_t i = 0; i < a_.size(); ++i) w -= a_[i] * c.xd(w_, static_cast<int>(i));
  return w;
}

void DiscreteTransferFunction::outputs(const Context& c) const {
  double y = b_[0] != 0 ? b_[0] * w_now(c) : 0.0;  // u is not read when it does not feed through
  for (size_t i = 1; i < b_.size(); ++i) y += b_[i] * c.xd(w_, static_cast<int>(i - 1));
  c.out(y_) = y;
}

void DiscreteTransferFunction::update(const Context& c) const {
  if (a_.empty()) return;
  auto next = c.xd_next(w_);
  const double w = w_now(c);
  for (size_t i = a_.size() - 1; i > 0; --i) next[i] = c.xd(w_, static_cast<int>(i - 1));
  next[0] = w;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DiscreteTransferFunction, "DiscreteTransferFunction", "discrete",
                        "y = num(z)/den(z) u, causal, direct form II, zero initial state")
