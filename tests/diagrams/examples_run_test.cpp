// Every diagram under diagrams/examples/ runs to its end time as `blocksim run` runs
// it: found on disk, so an example added later is covered without editing this test.
// What each one computes is checked by its own tests (example_loops_test.cpp,
// framework/events_test.cpp, discrete_test.cpp); this one guards that none of them
// rots: it loads, compiles, solves without a failure or a warning, and logs finite
// values on its whole output grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "framework/studies/runner.h"

namespace blocksim {
namespace examples_run_test {

namespace fs = std::filesystem;

std::vector<std::string> example_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(BLOCKSIM_SOURCE_DIR "/diagrams/examples"))
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ExampleDiagrams, ThereAreExamplesOfEachFeature) {
  std::vector<std::string> files = example_files();
  for (const char* f : {"first_order_lag.xml", "pi_loop.xml", "algebraic_loop.xml", "dae_rc_network.xml",
                        "bouncing_ball.xml", "relay_oscillator.xml", "closed_loop_cascade_discrete.xml"})
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
}

class ExampleDiagram : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleDiagram, RunsToTheEndWithFiniteOutputs) {
  RunRequest r;
  r.diagram = std::string(BLOCKSIM_SOURCE_DIR "/diagrams/examples/") + GetParam();
  RunOutcome o = run_diagram(r);
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  EXPECT_TRUE(o.result.warnings.empty()) << o.result.warnings.front();
  ASSERT_GE(o.result.rows(), 2u);
  const std::vector<double> time = o.result.column("time");
  EXPECT_NEAR(time.back(), o.options.t_end, 1e-12);
  for (const auto& c : o.result.columns)
    for (double v : o.result.column(c)) ASSERT_TRUE(std::isfinite(v)) << c;
}

INSTANTIATE_TEST_SUITE_P(All, ExampleDiagram, ::testing::ValuesIn(example_files()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param.substr(0, p.param.size() - 4);
                         });

}  // namespace
}  // namespace blocksim
