#include "blocks/discontinuities/switch.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "blocks/equal_widths.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Switch::declare_params(ParamSchema& s) {
  s.scalar("threshold", "-", "0", "compared with in2")
      .text("criterion", "u2>=threshold", "when in1 passes: u2>=threshold, u2>threshold or u2~=0",
            checks::one_of({"u2>=threshold", "u2>threshold", "u2~=0"}));
}

Switch::Switch(const Params& p) : threshold_(p.scalar("threshold")) {
  const std::string& crit = p.text("criterion");
  criterion_ = crit == "u2>=threshold"  ? Criterion::AtLeast
               : crit == "u2>threshold" ? Criterion::Above
                                        : Criterion::NonZero;
  in1_ = declare_input("in1", Width::inherited());
  in2_ = declare_input("in2", 1);
  in3_ = declare_input("in3", Width::inherited());
  y_ = declare_output("y", Width::of(in1_), Depends::all_inputs());
  if (criterion_ != Criterion::NonZero) {
    threshold_zc_ = declare_zero_crossing("threshold");
    first_ = declare_mode("passes_in1", 1);
  }
  declare_partials();
}

bool Switch::passes_first(double u2) const {
  switch (criterion_) {
    case Criterion::AtLeast:
      return u2 >= threshold_;
    case Criterion::Above:
      return u2 > threshold_;
    case Criterion::NonZero:
      return u2 != 0;
  }
  return false;
}

void Switch::outputs(const Context& c) const {
  const bool first = criterion_ == Criterion::NonZero ? passes_first(c.in(in2_)) : c.mode(first_) != 0;
  auto src = c.in_vec(first ? in1_ : in3_);
  auto y = c.out_vec(y_);
  assert(src.size() == y.size() && "Switch in1 and in3 must have equal widths");
  std::copy(src.begin(), src.end(), y.begin());
}

void Switch::zero_crossings(const Context& c) const { c.zc(threshold_zc_) = c.in(in2_) - threshold_; }

void Switch::update_modes(const Context& c) const {
  const int crossed = c.crossed(threshold_zc_);
  const bool first = crossed > 0 ? true : crossed < 0 ? false : passes_first(c.in(in2_));
  c.set_mode(first_, first ? 1 : 0);
}

std::string Switch::check_widths(std::span<const int> widths) const {
  return equal_widths(inputs(), widths, {in1_.index, in3_.index});
}

void Switch::partials(const Context& c, const Partials& p) const {
  const bool first = criterion_ == Criterion::NonZero ? passes_first(c.in(in2_)) : c.mode(first_) != 0;
  const InputPort passing = first ? in1_ : in3_;
  for (int i = 0, n = static_cast<int>(c.out_vec(y_).size()); i < n; ++i) p.dy_du(y_, passing, i, i) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Switch, "Switch", "discontinuities",
                        "y = in1 if in2 meets the criterion, else in3")
