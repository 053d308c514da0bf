#include "models/pneumatic/pneumatic_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "framework/model/param_binding.h"
#include "framework/registry.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::pneumatic {
namespace pneumatic_line_test {

// tau = l / sqrt(k R T); phi = exp(-(32 mu / D^2) R T l / (2 P c)) (Richer & Hurmuzlu 2000).
TEST(PneumaticLine, DelayAndAttenuationFollowTheTubeModel) {
  const BlockType& t = Registry::instance().get("PneumaticLine");
  PneumaticLine line(bind_params(t.schema, {{"l", "2"}, {"D", "3e-3"}}, NameLookup{}));
  const double c = std::sqrt(1.4 * 287 * 293.15);
  EXPECT_NEAR(line.delay(), 2 / c, 1e-15);
  const double rt = 32 * 1.81e-5 / 9e-6;
  EXPECT_NEAR(line.attenuation(3e5), std::exp(-rt * 287 * 293.15 * 2 / (2 * 3e5 * c)), 1e-15);
  EXPECT_LT(line.attenuation(2e5), line.attenuation(6e5));  // friction matters more at low pressure
}

TEST(PneumaticLine, ChamberEndFlowLagsTheValveEnd) {
  testing::BlockHarness h("PneumaticLine");
  h.set_input("mdot_in", 2e-3);
  h.set_input("P", 4e5);
  h.states() = {1e-3};
  const std::vector<double> dx = h.derivatives(0);
  const BlockType& t = Registry::instance().get("PneumaticLine");
  PneumaticLine line(bind_params(t.schema, {}, NameLookup{}));
  EXPECT_NEAR(dx[0], (line.attenuation(4e5) * 2e-3 - 1e-3) / line.delay(), 1e-9);
  EXPECT_DOUBLE_EQ(h.output("mdot"), 1e-3);
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

}  // namespace
}  // namespace blocksim::pneumatic
