#include "blocks/discontinuities/hit_crossing.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void HitCrossing::declare_params(ParamSchema& s) {
  s.scalar("offset", "-", "0", "the level whose crossing is an event")
      .text("direction", "either", "which crossings count: rising, falling or either",
            checks::one_of({"rising", "falling", "either"}));
}

HitCrossing::HitCrossing(const Params& p) : offset_(p.scalar("offset")) {
  const std::string& d = p.text("direction");
  const Crossing direction = d == "rising" ? Crossing::Rising : d == "falling" ? Crossing::Falling : Crossing::Either;
  u_ = declare_input("u", 1);
  count_ = declare_output("count", 1, Depends::none());
  level_ = declare_zero_crossing("level", 1, direction);
  n_ = declare_mode("count", 0);
}

void HitCrossing::outputs(const Context& c) const { c.out(count_) = c.mode(n_); }

void HitCrossing::zero_crossings(const Context& c) const { c.zc(level_) = c.in(u_) - offset_; }

void HitCrossing::on_crossing(const Context& c) const {
  if (c.crossed(level_) != 0) c.set_mode(n_, c.mode(n_) + 1);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::HitCrossing, "HitCrossing", "discontinuities",
                        "an event where u crosses offset (rising, falling or either); count of them")
