// `blocksim run --linear-solver`: accepted values reach the solver and the summary;
// others exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kBinary = BLOCKSIM_BINARY_DIR "/bin/blocksim";
const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";

class CliLinearSolver : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "blocksim_ls_XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit code and stdout+stderr of blocksim with these arguments.
  std::pair<int, std::string> run(const std::vector<std::string>& args) const {
    std::string cmd = kBinary;
    for (const auto& a : args) cmd += " '" + a + "'";
    cmd += " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
  }

  nlohmann::json summary(const std::string& linear_solver) const {
    fs::path json = dir_ / (linear_solver + ".json");
    auto [code, out] = run({"run", kCascade, "--t-end", "0.2", "--linear-solver", linear_solver, "--out",
                            (dir_ / (linear_solver + ".csv")).string(), "--json", json.string()});
    EXPECT_EQ(code, 0) << out;
    EXPECT_THAT(out, HasSubstr("solver cvode-bdf (" + (linear_solver == "auto" ? std::string("dense") : linear_solver) +
                               "): "));
    std::ifstream in(json);
    std::stringstream s;
    s << in.rdbuf();
    return nlohmann::json::parse(s.str());
  }

  fs::path dir_;
};

TEST_F(CliLinearSolver, EachChoiceReachesTheSolverAndTheSummary) {
  for (const char* ls : {"dense", "band", "klu"}) EXPECT_EQ(summary(ls)["solver"]["linear_solver"], ls);
  // Seven states: auto takes the dense solver.
  EXPECT_EQ(summary("auto")["solver"]["linear_solver"], "dense");
}

TEST_F(CliLinearSolver, AnUnknownChoiceExits2) {
  auto [code, out] = run({"run", kCascade, "--linear-solver", "lapack", "--out", (dir_ / "x.csv").string()});
  EXPECT_EQ(code, 2);
  EXPECT_THAT(out, HasSubstr("--linear-solver"));
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

}  // namespace
