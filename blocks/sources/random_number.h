// RandomNumber: normally distributed random numbers held over each sample period
// (Simulink's Random Number), reproducible: sample k (t_k = offset + k*Ts) is
//   y_k = mean + sqrt(variance) * n(seed, k)
// with n the counter-based standard normal of counter_rng.h, so the sequence
// depends on the seed and the sample index only.
// Ports: out y (scalar). Sample time: discrete Ts, offset.
// Parameters: mean [-], variance [-] >= 0, seed [-] (whole number >= 0), Ts [s], offset [s].
#pragma once

#include <cstdint>

#include "framework/block.h"

namespace blocksim::blocks {

class RandomNumber : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit RandomNumber(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double mean_, sigma_;
  std::uint64_t seed_;
  SampleTime sample_;
  OutputPort y_;
};

// The index k of the sample hit at t (offset + k*Ts, rounded), 0 before the first.
std::uint64_t sample_index(double t, const SampleTime& st);
// ParamSchema entry "seed" and its value.
void declare_seed_param(ParamSchema& s);
std::uint64_t seed_from(const Params& p);

}  // namespace blocksim::blocks
