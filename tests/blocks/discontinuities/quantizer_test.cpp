#include "blocks/discontinuities/quantizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "tests/blocks/simulate_diagram.h"

namespace blocksim::blocks {
namespace quantizer_test {

TEST(Quantizer, RoundsToMultiplesOfTheInterval) {
  testing::BlockHarness h("Quantizer", {{"q", "0.5"}});
  h.set_input("u", std::vector{0.2, 0.26, -0.74, 3.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.0, 0.5, -0.5, 3.0}));
}

// The level holds between events, moves by one at a located crossing, is absolute
// (calling update_modes again changes nothing) and follows an input that jumps
// across several levels at once.
TEST(Quantizer, LevelsChangeAtCrossingsIdempotently) {
  testing::BlockHarness h("Quantizer", {{"q", "1"}});
  h.set_follow_modes(false);
  h.set_input("u", 0.3);
  h.update_modes(0);
  EXPECT_EQ(h.mode("level"), 0);
  const std::vector<double> g = h.zero_crossings(0);  // down: u + 1/2, up: u - 1/2
  EXPECT_NEAR(g[0], 0.8, 1e-15);
  EXPECT_NEAR(g[1], -0.2, 1e-15);
  h.set_input("u", 0.5);
  h.set_crossing("up", 1);
  for (int i = 0; i < 3; ++i) h.update_modes(0);
  EXPECT_EQ(h.mode("level"), 1);
  h.clear_crossings();
  h.set_input("u", -3.2);
  h.update_modes(0);
  EXPECT_EQ(h.mode("level"), -3);
  h.set_input("u", -3.5);
  h.set_crossing("down", -1);
  h.update_modes(0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("level"), -4);
}

// A ramp u = t through a quantizer of q = 0.25: one event per level, at (k + 1/2) q.
TEST(Quantizer, EventsOfARampAreAtTheHalfLevels) {
  Diagram d("q");
  d.add("Ramp", "u", {{"slope", "1"}});
  d.add("Quantizer", "qz", {{"q", "0.25"}});
  d.add("Integrator", "area");  // a state, so the solver integrates and locates the events
  d.connect("u", "qz.u");
  d.connect("qz", "area.u");
  d.log("qz", "y");
  SimulationResult r = test_support::simulate_diagram(std::move(d), 1, 0.01, 1e-6);
  ASSERT_FALSE(r.failure);
  std::vector<double> times;
  for (const auto& e : r.events)
    if (e.block == "qz") times.push_back(e.time);
  ASSERT_EQ(times.size(), 4u);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(times[k], (k + 0.5) * 0.25, 1e-9);
  const std::vector<double> t = r.column("time"), y = r.column("y");
  for (size_t i = 0; i < t.size(); ++i)
    if (std::abs(std::fmod(t[i], 0.25) - 0.125) > 1e-6) {
      EXPECT_EQ(y[i], 0.25 * std::round(t[i] / 0.25)) << t[i];
    }
}

}  // namespace
}  // namespace blocksim::blocks
