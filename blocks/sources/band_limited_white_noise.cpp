#include "blocks/sources/band_limited_white_noise.h"

#include <cmath>

#include "blocks/discrete/sample_time_params.h"
#include "blocks/sources/counter_rng.h"
#include "blocks/sources/random_number.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void BandLimitedWhiteNoise::declare_params(ParamSchema& s) {
  s.scalar("power", "-", "0.1", "noise power: the height of the PSD [units^2 s]", checks::nonnegative());
  declare_seed_param(s);
  declare_sample_time_params(s);
}

BandLimitedWhiteNoise::BandLimitedWhiteNoise(const Params& p) : seed_(seed_from(p)), sample_(sample_time_from(p)) {
  scale_ = std::sqrt(p.scalar("power") / sample_.period);
  declare_sample_time(sample_);
  y_ = declare_output("y", 1, Depends::none());
}

void BandLimitedWhiteNoise::outputs(const Context& c) const {
  c.out(y_) = scale_ * counter_normal(seed_, sample_index(c.time(), sample_));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::BandLimitedWhiteNoise, "BandLimitedWhiteNoise", "sources",
                        "white noise of PSD `power` sampled and held at Ts: y = sqrt(power/Ts) n, seeded")
