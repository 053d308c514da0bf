// `blocksim trim`, `linearize`, `bode`, `run --initial` and `check`'s linearisation
// line, as a user runs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/analysis/analysis_fixtures.h"
#include "tests/tools/cli_support.h"

namespace blocksim::cli_testing {
namespace analysis_cli_test {

const std::string kDiagrams = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/";

class AnalysisCli : public CliTest {
 protected:
  // The PI loop around K/(s + 1) of loop_margins_test.cpp: PM = 109.4712 deg.
  std::string write_pi_loop() {
    const auto file = path("pi_lag.xml");
    std::ofstream(file) << analysis::testing::pi_loop_xml();
    return file.string();
  }
};

TEST_F(AnalysisCli, BodeWritesCsvJsonAndTheMargins) {
  const auto diagram = write_pi_loop();
  const auto r = run({"bode", diagram, "--open", "u", "--out", path("b.csv").string(), "--json",
                      path("b.json").string(), "--points", "200", "--f-min", "0.001", "--f-max", "100"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("phase margin 109.5 deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gain margin: infinite"), std::string::npos) << r.out;
  const std::string csv = slurp(path("b.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "frequency_hz,mag_db u/u,phase_deg u/u");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 201);
  const auto j = nlohmann::json::parse(slurp(path("b.json")));
  EXPECT_NEAR(j["frequency_response"]["u/u"]["phase_margin_deg"]["margin"].get<double>(), 109.4712, 1e-3);
  EXPECT_EQ(j["jacobian"], "analytic");
}

TEST_F(AnalysisCli, BodePlotIsAPng) {
  const auto r = run({"bode", write_pi_loop(), "--open", "u", "--out", path("b.csv").string(), "--plot",
                      path("b.png").string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string png = slurp(path("b.png"));
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(AnalysisCli, LinearizeMatricesAndJson) {
  const auto r = run({"linearize", write_pi_loop(), "--input", "ref.y", "--output", "y", "--json",
                      path("l.json").string(), "--matrices", path("m").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Jacobian analytic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("poles:"), std::string::npos);
  // Closed loop y/r = (s + 0.5)/(s^2 + 2 s + 0.5): DC gain 1.
  EXPECT_NE(r.out.find("DC gain 1\n"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(path("l.json")));
  EXPECT_EQ(j["A"].size(), j["states"].size());
  EXPECT_EQ(slurp(path("m") / "D.txt"), "0\n");
  EXPECT_NE(slurp(path("m") / "names.txt").find("# inputs\nref.y\n"), std::string::npos);
}

TEST_F(AnalysisCli, UnknownSignalIsBadInputAndWritesNothing) {
  const auto r = run({"linearize", write_pi_loop(), "--input", "reff", "--output", "y", "--json",
                      path("l.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no signal 'reff'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("l.json")));
}

TEST_F(AnalysisCli, TrimWritesAnOperatingPointThatRunLoads) {
  // The PI loop settles at y = 1: the integrator holds u = 1, the plant state 1.
  const auto diagram = write_pi_loop();
  const auto r = run({"trim", diagram, "--out", path("op.xml").string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const std::string op = slurp(path("op.xml"));
  const std::string key = "<state name=\"plant.x\" value=\"";
  ASSERT_NE(op.find(key), std::string::npos) << op;
  EXPECT_NEAR(std::stod(op.substr(op.find(key) + key.size())), 1.0, 1e-9) << op;
  // Started there, the run stays there.
  const auto run_r = run({"run", diagram, "--initial", path("op.xml").string(), "--out", path("r.csv").string(),
                          "--quiet"});
  ASSERT_EQ(run_r.code, 0) << run_r.err;
  const std::string csv = slurp(path("r.csv"));
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 1.0, 1e-12);  // time
  EXPECT_NEAR(std::stod(last.substr(last.find(',') + 1)), 1.0, 1e-9) << last;
}

TEST_F(AnalysisCli, RunInitialWithAnUnknownStateIsBadInput) {
  std::ofstream(path("bad.xml")) << "<?xml version=\"1.0\"?>\n<parameters>\n  <state name=\"plant.xx\" value=\"1\"/>\n</parameters>\n";
  const auto r = run({"run", write_pi_loop(), "--initial", path("bad.xml").string(), "--out", path("r.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.xml:3: error: no state 'plant.xx'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("r.csv")));
}

TEST_F(AnalysisCli, TrimAtTimeStartsFromASnapshot) {
  // From the state at t = 5 s of the step response; the equilibrium is the same.
  const auto r = run({"trim", write_pi_loop(), "--at-time", "5", "--out", path("op.xml").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string key = "plant.x = ";
  ASSERT_NE(r.out.find(key), std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(r.out.find(key) + key.size())), 1.0, 1e-8) << r.out;
}

TEST_F(AnalysisCli, CheckSaysWhetherTheLinearisationIsAnalytic) {
  const auto r = run({"check", kDiagrams + "closed_loop_cascade.xml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("linearisation (blocksim linearize): analytic at any analysis point"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace blocksim::cli_testing
