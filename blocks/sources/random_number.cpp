#include "blocks/sources/random_number.h"

#include <cmath>

#include "blocks/discrete/sample_time_params.h"
#include "blocks/sources/counter_rng.h"
#include "framework/registry.h"

namespace blocksim::blocks {

std::uint64_t sample_index(double t, const SampleTime& st) {
  const double k = std::round((t - st.offset) / st.period);
  return k > 0 ? static_cast<std::uint64_t>(k) : 0;
}

void declare_seed_param(ParamSchema& s) {
  s.integer("seed", "0", "seed of the random sequence (same seed, same sequence)", checks::nonnegative());
}

std::uint64_t seed_from(const Params& p) { return static_cast<std::uint64_t>(p.integer("seed")); }

void RandomNumber::declare_params(ParamSchema& s) {
  s.scalar("mean", "-", "0", "mean of the output").scalar("variance", "-", "1", "variance of the output",
                                                          checks::nonnegative());
  declare_seed_param(s);
  declare_sample_time_params(s);
}

RandomNumber::RandomNumber(const Params& p)
    : mean_(p.scalar("mean")), sigma_(std::sqrt(p.scalar("variance"))), seed_(seed_from(p)), sample_(sample_time_from(p)) {
  declare_sample_time(sample_);
  y_ = declare_output("y", 1, Depends::none());
}

void RandomNumber::outputs(const Context& c) const {
  c.out(y_) = mean_ + sigma_ * counter_normal(seed_, sample_index(c.time(), sample_));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::RandomNumber, "RandomNumber", "sources",
                        "normal random numbers held over each sample period, seeded and reproducible")
