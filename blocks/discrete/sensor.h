// Sensor: a measuring chain (transducer, noise, ADC) sampled at Ts, such as the
// pneumatic actuator's position and pressure sensors:
//   y_k = clamp(q * round((u(t_k) + sigma * n(seed, k)) / q), lower, upper)
// n is the counter-based standard normal of blocks/sources/counter_rng.h, so the
// noise depends on the seed and the sample index only (reproducible across runs,
// --jobs and ranks); q = 0 means no quantisation. Between samples y is held (an
// ADC's sample and hold). A 16-bit ADC over a range R has q = R / 2^16.
// Ports: in u (any rate), out y. Sample time: discrete Ts, offset.
// Parameters: sigma [units of u] >= 0 (noise standard deviation), q [units of u] >= 0
//   (resolution), lower, upper [units of u] (measuring range, may be infinite),
//   seed, Ts [s], offset [s].
#pragma once

#include <cstdint>

#include "framework/block.h"

namespace blocksim::blocks {

class Sensor : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Sensor(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double sigma_, q_, lower_, upper_;
  std::uint64_t seed_;
  SampleTime sample_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
