#include "blocks/discrete/sensor.h"

#include <algorithm>
#include <cmath>

#include "blocks/discrete/sample_time_params.h"
#include "blocks/sources/counter_rng.h"
#include "blocks/sources/random_number.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Sensor::declare_params(ParamSchema& s) {
  s.scalar("sigma", "-", "0", "noise standard deviation, in units of the input", checks::nonnegative())
      .scalar("q", "-", "0", "resolution (quantisation step; 0: none)", checks::nonnegative())
      .scalar("lower", "-", "-inf", "lower end of the measuring range")
      .allow_infinite()
      .scalar("upper", "-", "inf", "upper end of the measuring range")
      .allow_infinite();
  declare_seed_param(s);
  declare_sample_time_params(s);
}

Sensor::Sensor(const Params& p)
    : sigma_(p.scalar("sigma")),
      q_(p.scalar("q")),
      lower_(p.scalar("lower")),
      upper_(p.scalar("upper")),
      seed_(seed_from(p)),
      sample_(sample_time_from(p)) {
  if (!(lower_ < upper_)) throw ParamError("lower", "parameter 'lower' must be below 'upper'");
  declare_sample_time(sample_, InputRates::Any);
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, Depends::on({u_}));
}

void Sensor::outputs(const Context& c) const {
  double y = c.in(u_) + sigma_ * counter_normal(seed_, sample_index(c.time(), sample_));
  if (q_ > 0) y = q_ * std::round(y / q_);
  c.out(y_) = std::clamp(y, lower_, upper_);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sensor, "Sensor", "discrete",
                        "sampled sensor: input plus seeded Gaussian noise, quantised to q, clipped to its range")
