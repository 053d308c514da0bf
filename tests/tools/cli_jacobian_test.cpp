// `blocksim run --jacobian`: each choice reaches the solver, the summary and the
// JSON's solver section; an unknown one, or `analytic` where a block has no
// partials, exits 2 saying why.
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

namespace cli_jacobian_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kBinary = BLOCKSIM_BINARY_DIR "/bin/blocksim";
const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";

// An integrator loop through an Fcn, which has no partial derivatives.
const char* kFcnLoop = R"(<diagram name="fcn_loop" version="1">
  <block type="Integrator" name="x" x0="1"/>
  <block type="Fcn" name="decay" expr="-2*u"/>
  <connect from="x" to="decay"/>
  <connect from="decay" to="x"/>
  <log signal="x" as="x"/>
  <simulation t_end="0.5"/>
</diagram>
)";

class CliJacobian : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "blocksim_jac_XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }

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

  nlohmann::json summary(const std::string& diagram, const std::string& jacobian) const {
    fs::path json = dir_ / (jacobian + ".json");
    auto [code, out] = run({"run", diagram, "--t-end", "0.2", "--jacobian", jacobian, "--out",
                            (dir_ / (jacobian + ".csv")).string(), "--json", json.string()});
    EXPECT_EQ(code, 0) << out;
    std::ifstream in(json);
    std::stringstream s;
    s << in.rdbuf();
    return nlohmann::json::parse(s.str());
  }

  fs::path dir_;
};

TEST_F(CliJacobian, EachChoiceReachesTheSolverAndTheSummary) {
  nlohmann::json fd = summary(kCascade, "fd"), analytic = summary(kCascade, "analytic");
  EXPECT_EQ(fd["solver"]["jacobian"], "fd");
  EXPECT_EQ(analytic["solver"]["jacobian"], "analytic");
  EXPECT_EQ(summary(kCascade, "auto")["solver"]["jacobian"], "analytic");  // every block has partials
  EXPECT_LT(analytic["solver"]["rhs_evals"].get<long>(), fd["solver"]["rhs_evals"].get<long>());
  EXPECT_GT(analytic["solver"]["jac_s"].get<double>(), 0.0);
  auto [code, out] = run({"run", kCascade, "--t-end", "0.05", "--jacobian", "analytic", "--out",
                          (dir_ / "x.csv").string()});
  EXPECT_EQ(code, 0);
  EXPECT_THAT(out, HasSubstr(" Jacobians (analytic), "));
}

TEST_F(CliJacobian, AutoFallsBackWhereABlockHasNoPartials) {
  const fs::path diagram = dir_ / "fcn_loop.xml";
  std::ofstream(diagram) << kFcnLoop;
  EXPECT_EQ(summary(diagram.string(), "auto")["solver"]["jacobian"], "fd");
  auto [code, out] = run({"run", diagram.string(), "--jacobian", "analytic", "--out", (dir_ / "y.csv").string()});
  EXPECT_EQ(code, 2) << out;
  EXPECT_THAT(out, HasSubstr("jacobian 'analytic' is not available: block 'decay' (Fcn) provides no partial derivatives"));
}

TEST_F(CliJacobian, CheckSaysWhetherTheAnalyticJacobianIsAvailable) {
  auto [code, out] = run({"check", kCascade});
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr("analytic Jacobian: available\n"));
  const fs::path diagram = dir_ / "fcn_loop.xml";
  std::ofstream(diagram) << kFcnLoop;
  auto [code2, out2] = run({"check", diagram.string()});
  EXPECT_EQ(code2, 0) << out2;
  EXPECT_THAT(out2, HasSubstr("analytic Jacobian: none, block 'decay' (Fcn) provides no partial derivatives\n"));
}

TEST_F(CliJacobian, AnUnknownChoiceExits2) {
  auto [code, out] = run({"run", kCascade, "--jacobian", "symbolic", "--out", (dir_ / "x.csv").string()});
  EXPECT_EQ(code, 2);
  EXPECT_THAT(out, HasSubstr("--jacobian"));
  EXPECT_THAT(out, HasSubstr("symbolic"));
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

}  // namespace
