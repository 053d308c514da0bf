#include "blocks/sources/band_limited_white_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace band_limited_white_noise_test {

// Variance power/Ts: the held samples carry PSD `power` at low frequencies.
TEST(BandLimitedWhiteNoise, SampleVarianceIsPowerOverTs) {
  testing::BlockHarness h("BandLimitedWhiteNoise", {{"power", "0.02"}, {"Ts", "0.005"}, {"seed", "3"}});
  const int n = 20000;
  double sum = 0, sq = 0;
  for (int k = 0; k < n; ++k) {
    h.compute_outputs(k * 0.005);
    sum += h.output("y");
    sq += h.output("y") * h.output("y");
  }
  const double var = sq / n - (sum / n) * (sum / n);
  EXPECT_NEAR(var, 0.02 / 0.005, 4 * 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum / n, 0.0, 4 * 2 / std::sqrt(n));
}

}  // namespace
}  // namespace blocksim::blocks
