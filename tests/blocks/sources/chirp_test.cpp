#include "blocks/sources/chirp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "framework/model/param_binding.h"
#include "framework/registry.h"
#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace chirp_test {

std::unique_ptr<Chirp> chirp(const std::map<std::string, std::string>& given) {
  const BlockType& t = Registry::instance().get("Chirp");
  return std::make_unique<Chirp>(bind_params(t.schema, given, NameLookup{}));
}

// The phase is the integral of 2 pi f: its central difference is 2 pi f(t).
TEST(Chirp, PhaseIsTheIntegralOfTheFrequency) {
  for (const char* sweep : {"linear", "logarithmic"}) {
    auto c = chirp({{"f0", "0.5"}, {"f1", "8"}, {"T", "4"}, {"sweep", sweep}});
    EXPECT_DOUBLE_EQ(c->frequency(0), 0.5) << sweep;
    EXPECT_NEAR(c->frequency(4), 8.0, 1e-12) << sweep;
    EXPECT_EQ(c->phase(0), 0.0);
    for (double t : {0.3, 2.0, 3.9, 5.5}) {
      const double h = 1e-5;
      EXPECT_NEAR((c->phase(t + h) - c->phase(t - h)) / (2 * h), 2 * M_PI * c->frequency(t), 1e-5) << sweep << t;
    }
  }
  auto log = chirp({{"f0", "1"}, {"f1", "100"}, {"T", "2"}, {"sweep", "logarithmic"}});
  EXPECT_NEAR(log->frequency(1), 10.0, 1e-12);  // geometric mean at half time
}

TEST(Chirp, OutputIsTheSineOfThePhase) {
  testing::BlockHarness h("Chirp", {{"amplitude", "2"}, {"f0", "1"}, {"f1", "3"}, {"T", "1"}});
  h.compute_outputs(0.5);
  EXPECT_NEAR(h.output("y"), 2 * std::sin(2 * M_PI * (0.5 + 2 * 0.25 / 2)), 1e-14);
  EXPECT_TRUE(test_support::rejects_param("Chirp", {{"f0", "0"}, {"sweep", "logarithmic"}}, "f0", "> 0 for a logarithmic"));
}

}  // namespace
}  // namespace blocksim::blocks
