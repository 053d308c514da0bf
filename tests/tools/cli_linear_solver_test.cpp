// `blocksim run --linear-solver`: accepted values reach the solver and the summary;
// others exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"

namespace blocksim {
namespace cli_linear_solver_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";

class CliLinearSolver : public cli_testing::CliTest {
 protected:
  // Exit code and stdout+stderr of blocksim with these arguments.
  std::pair<int, std::string> run_merged(const std::vector<std::string>& args) const {
    Result r = run(args);
    return {r.code, r.out + r.err};
  }

  nlohmann::json summary(const std::string& linear_solver) const {
    fs::path json = dir_ / (linear_solver + ".json");
    auto [code, out] = run_merged({"run", kCascade, "--t-end", "0.2", "--linear-solver", linear_solver, "--out",
                                  (dir_ / (linear_solver + ".csv")).string(), "--json", json.string()});
    EXPECT_EQ(code, 0) << out;
    EXPECT_THAT(out, HasSubstr("solver cvode-bdf (" + (linear_solver == "auto" ? std::string("dense") : linear_solver) +
                               "): "));
    return nlohmann::json::parse(cli_testing::slurp(json));
  }
};

TEST_F(CliLinearSolver, EachChoiceReachesTheSolverAndTheSummary) {
  for (const char* ls : {"dense", "band", "klu"}) EXPECT_EQ(summary(ls)["solver"]["linear_solver"], ls);
  // Seven states: auto takes the dense solver.
  EXPECT_EQ(summary("auto")["solver"]["linear_solver"], "dense");
}

TEST_F(CliLinearSolver, AnUnknownChoiceExits2) {
  auto [code, out] = run_merged({"run", kCascade, "--linear-solver", "lapack", "--out", (dir_ / "x.csv").string()});
  EXPECT_EQ(code, 2);
  EXPECT_THAT(out, HasSubstr("--linear-solver"));
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

}  // namespace
}  // namespace blocksim
