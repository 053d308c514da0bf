#include "blocks/math/sum.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "blocks/equal_widths.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Sum::declare_params(ParamSchema& s) {
  s.text("signs", "++", "one '+' or '-' per input, in port order", checks::all_of({checks::chars_in("+-"), checks::port_count()}))
      .sets_port_count("inputs");
}

Sum::Sum(const Params& p) {
  for (char sign : p.text("signs")) {
    sign_.push_back(sign == '+' ? 1.0 : -1.0);
    in_.push_back(declare_input("in" + std::to_string(in_.size() + 1), Width::inherited()));
  }
  y_ = declare_output("y", Width::of(in_[0]), Depends::all_inputs());
  declare_partials();
  if (in_.size() == 2) sign1_ = sign_[0], sign2_ = sign_[1], in1_ = in_[0], in2_ = in_[1];
}

namespace {

// The general case, out of line so that the scalar path below stays short.
[[gnu::noinline]] void sum_vectors(const Context& c, const std::vector<double>& sign,
                                   const std::vector<InputPort>& in, std::span<double> y) {
  std::fill(y.begin(), y.end(), 0.0);
  for (size_t k = 0; k < in.size(); ++k) {
    auto u = c.in_vec(in[k]);
    assert(u.size() == y.size() && "Sum inputs must have equal widths");
    for (size_t i = 0; i < y.size(); ++i) y[i] += sign[k] * u[i];
  }
}

}  // namespace

void Sum::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  if (y.size() != 1) return sum_vectors(c, sign_, in_, y);
  // Scalar signals (the usual case: an error, a net flow): the same additions in the
  // same order as sum_vectors, so the results are identical.
  // Two of them (an error, a net flow: every Sum of the shipped diagrams) without the
  // loop; the same value (the loop's 0 + s1*a adds nothing but the sign of a zero).
  if (in2_.index >= 0) {
    y[0] = sign1_ * c.in(in1_) + sign2_ * c.in(in2_);
    return;
  }
  double acc = 0.0;
  for (size_t k = 0; k < in_.size(); ++k) acc += sign_[k] * c.in(in_[k]);
  y[0] = acc;
}

std::string Sum::check_widths(std::span<const int> widths) const {
  return equal_widths(inputs(), widths);
}

void Sum::partials(const Context& c, const Partials& p) const {
  const int n = static_cast<int>(c.out_vec(y_).size());
  for (size_t k = 0; k < in_.size(); ++k)
    for (int i = 0; i < n; ++i) p.dy_du(y_, in_[k], i, i) = sign_[k];
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sum, "Sum", "math",
                        "y = sum of the inputs, each signed by `signs` (\"+-\": in1 - in2)")
