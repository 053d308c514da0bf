#include "blocks/sources/sine.h"

#include <gtest/gtest.h>

#include <numbers>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace sine_test {

using std::numbers::pi;

// amplitude 2, 0.5 Hz (period 2 s), bias 1.
testing::BlockHarness make(const std::string& phase = "0") {
  return testing::BlockHarness(
      "Sine", {{"amplitude", "2"}, {"frequency", "0.5"}, {"bias", "1"}, {"phase", phase}});
}

TEST(Sine, ValuesAtQuarterPeriods) {
  auto h = make();
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 1.0, 1e-12);
  EXPECT_NEAR(h.output("dy"), 2 * pi, 1e-12);  // 2*pi*f*A = 2*pi*0.5*2
  h.compute_outputs(0.5);
  EXPECT_NEAR(h.output("y"), 3.0, 1e-12);
  EXPECT_NEAR(h.output("dy"), 0.0, 1e-12);
  h.compute_outputs(1.5);
  EXPECT_NEAR(h.output("y"), -1.0, 1e-12);
}

TEST(Sine, PhaseShiftsTheWave) {
  auto h = make("pi/2");
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 3.0, 1e-12);
  EXPECT_NEAR(h.output("dy"), 0.0, 1e-12);
  h.compute_outputs(1.0);
  EXPECT_NEAR(h.output("y"), -1.0, 1e-12);
}

TEST(Sine, DyIsTheDerivativeOfY) {
  auto h = make("0.3");
  const double t = 0.37, dt = 1e-6;
  h.compute_outputs(t + dt);
  double y_plus = h.output("y");
  h.compute_outputs(t - dt);
  double y_minus = h.output("y");
  h.compute_outputs(t);
  EXPECT_NEAR(h.output("dy"), (y_plus - y_minus) / (2 * dt), 1e-6);
}

TEST(Sine, HasNoInputsAndNoDiscontinuities) {
  auto h = make();
  EXPECT_TRUE(h.block().inputs().empty());
  EXPECT_TRUE(h.discontinuities(0, 10).empty());
}

TEST(Sine, RejectsNegativeFrequency) {
  EXPECT_TRUE(test_support::rejects_param("Sine", {{"frequency", "-1"}}, "frequency", ">= 0"));
}

}  // namespace
}  // namespace blocksim::blocks
