// The generic block types are registered under the names and libraries the diagrams use.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "framework/registry.h"

namespace blocksim::blocks {
namespace library_test {

TEST(Library, EveryGenericBlockIsRegistered) {
  const std::vector<std::pair<std::string, std::string>> expected{
      {"Constant", "sources"},
      {"Step", "sources"},
      {"Ramp", "sources"},
      {"Sine", "sources"},
      {"PiecewiseSine", "sources"},
      {"Clock", "sources"},
      {"Gain", "math"},
      {"Sum", "math"},
      {"Product", "math"},
      {"Abs", "math"},
      {"Sign", "math"},
      {"Fcn", "math"},
      {"MinMax", "math"},
      {"Integrator", "continuous"},
      {"Derivative", "continuous"},
      {"TransferFunction", "continuous"},
      {"Saturation", "discontinuities"},
      {"DeadZone", "discontinuities"},
      {"RateLimiter", "discontinuities"},
      {"Switch", "discontinuities"},
      {"P", "control"},
      {"PID", "control"},
      {"Mux", "routing"},
      {"Demux", "routing"},
      {"Terminator", "sinks"},
      // Issue 19.
      {"StateSpace", "continuous"},
      {"ZeroPole", "continuous"},
      {"SecondOrderIntegrator", "continuous"},
      {"Lookup1D", "tables"},
      {"Lookup2D", "tables"},
      {"Polynomial", "math"},
      {"MathFunction", "math"},
      {"Trigonometric", "math"},
      {"Bias", "math"},
      {"MatrixGain", "math"},
      {"DotProduct", "math"},
      {"Selector", "routing"},
      {"FromFile", "sources"},
      {"Pulse", "sources"},
      {"Square", "sources"},
      {"Sawtooth", "sources"},
      {"Chirp", "sources"},
      {"RandomNumber", "sources"},
      {"BandLimitedWhiteNoise", "sources"},
      {"RepeatingSequence", "sources"},
      {"Quantizer", "discontinuities"},
      {"CoulombViscousFriction", "discontinuities"},
      {"Sensor", "discrete"}};
  for (const auto& [name, library] : expected) {
    SCOPED_TRACE(name);
    const BlockType* t = Registry::instance().find(name);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->library, library);
    EXPECT_FALSE(t->doc.empty());
    for (const auto& spec : t->schema.specs()) EXPECT_FALSE(spec.doc.empty()) << spec.name;
  }
}

}  // namespace
}  // namespace blocksim::blocks
