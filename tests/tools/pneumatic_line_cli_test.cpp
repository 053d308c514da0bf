// PneumaticLine as a user meets it through `blocksim`: bad parameters and the
// refusal of a diagram whose algebraic loop (which needs IDA) contains the line, or
// of IDA chosen for a diagram with a line, are bad input (exit 2, FILE:LINE naming the block, nothing written); the detailed
// actuator that uses the line loads and checks clean.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/cli_support.h"

namespace blocksim::cli_testing {
namespace pneumatic_line_cli_test {

class PneumaticLineCli : public CliTest {
 protected:
  // A line between a constant valve flow and a pressure; `pressure_from` drives its
  // P ("supply": a constant; "loop": 3 bar minus 1e7 times its own output).
  std::filesystem::path line_diagram(const std::string& line_attributes, const std::string& pressure_from) const {
    const std::filesystem::path p = path("line.xml");
    std::ofstream(p) << R"(<diagram name="line">
  <block type="Constant" name="valve" value="1e-3"/>
  <block type="Constant" name="supply" value="3e5"/>
  <block type="Gain" name="drop" K="1e7"/>
  <block type="Sum" name="loop" signs="+-"/>
  <block type="PneumaticLine" name="tube" )" << line_attributes << R"(/>
  <block type="Integrator" name="mass"/>
  <connect from="valve" to="tube.mdot_in"/>
  <connect from="supply" to="loop.in1"/>
  <connect from="tube" to="drop"/>
  <connect from="drop" to="loop.in2"/>
  <connect from=")" << pressure_from << R"(" to="tube.P"/>
  <connect from="tube" to="mass"/>
  <log signal="mass" as="mass"/>
  <simulation t_end="0.01"/>
</diagram>
)";
    return p;
  }
};

TEST_F(PneumaticLineCli, NonPositiveOrInfiniteParametersAreBadInputNamingBlockAndParameter) {
  for (const std::string bad : {"l=\"0\"", "D=\"-4e-3\"", "mu=\"0\"", "T=\"inf\"", "k=\"1\"", "R=\"nan\""}) {
    const std::filesystem::path diagram = line_diagram(bad, "supply");
    const Result r = run({"run", diagram.string(), "--out", path("y.csv").string()});
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out << r.err;
    const std::string name = bad.substr(0, bad.find('='));
    EXPECT_NE(r.err.find(diagram.string() + ":6: error:"), std::string::npos) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("'tube'"), std::string::npos) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("'" + name + "'"), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("y.csv"))) << bad;
  }
}

TEST_F(PneumaticLineCli, AnAlgebraicLoopThroughTheLineIsBadInputAndWritesNothing) {
  const std::filesystem::path diagram = line_diagram("", "loop");
  const Result r = run({"run", diagram.string(), "--out", path("y.csv").string()});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(diagram.string() + ":6: error: block 'tube' (PneumaticLine) records a signal history"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("this diagram's algebraic loops need ida"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("y.csv")));
  // Without the loop the same line runs, but not under an IDA the user chose.
  const std::filesystem::path no_loop = line_diagram("", "supply");
  const Result fine = run({"run", no_loop.string(), "--out", path("y.csv").string()});
  EXPECT_EQ(fine.code, 0) << fine.out << fine.err;
  std::filesystem::remove(path("y.csv"));
  const Result ida = run({"run", no_loop.string(), "--solver", "ida", "--out", path("y.csv").string()});
  EXPECT_EQ(ida.code, 2) << ida.out << ida.err;
  EXPECT_NE(ida.err.find("needs a solver that reports its steps (cvode-bdf, cvode-adams, rk4); ida does not: "
                         "choose one of those (the diagram has no algebraic loop)"),
            std::string::npos)
      << ida.err;
  EXPECT_FALSE(std::filesystem::exists(path("y.csv")));
}

TEST_F(PneumaticLineCli, TheDetailedActuatorChecksClean) {
  const Result r =
      run({"check", std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/variants/detailed_actuator/closed_loop_cascade.xml"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
}

// The lines are constants in a linearisation, and the output says so.
TEST_F(PneumaticLineCli, LinearizeNamesTheLinesItHoldsConstant) {
  const Result r = run({"linearize", std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/variants/detailed_actuator/open_loop_step.xml",
                        "--input", "u", "--output", "v", "--json", path("lin.json").string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("history blocks: constant, at their initial value (no past outside a run, no e^(-s tau)): "
                       "plant/line_A plant/line_B\n"),
            std::string::npos)
      << r.out;
  const nlohmann::json lin = nlohmann::json::parse(slurp(path("lin.json")));
  EXPECT_EQ(lin["constant_history_blocks"], nlohmann::json::array({"plant/line_A", "plant/line_B"})) << lin.dump();
}

}  // namespace
}  // namespace blocksim::cli_testing
