// BandLimitedWhiteNoise: white noise of a given power spectral density for a
// continuous system, sampled and held at Ts (Simulink's Band-Limited White Noise):
//   y_k = sqrt(power / Ts) * n(seed, k)
// A held sample of variance power/Ts has, at frequencies well below 1/Ts, the
// two-sided PSD power (Simulink's documentation of the block; Ts should be about
// 1/100 of the fastest time constant of interest).
// Ports: out y (scalar). Sample time: discrete Ts, offset.
// Parameters: power [units^2 s] >= 0 (the PSD height), seed, Ts [s], offset [s].
#pragma once

#include <cstdint>

#include "framework/block.h"

namespace blocksim::blocks {

class BandLimitedWhiteNoise : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit BandLimitedWhiteNoise(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double scale_;
  std::uint64_t seed_;
  SampleTime sample_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
