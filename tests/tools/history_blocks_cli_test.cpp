// The history blocks and MathFunction's domain errors as a user meets them through
// the `blocksim` command: exit codes and messages.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/tools/cli_support.h"

namespace blocksim::cli_testing {
namespace history_blocks_cli_test {

class HistoryBlocksCli : public CliTest {
 protected:
  // A diagram whose MathFunction `f` sees u (or u2, with u1 = 2) step from 1 to
  // `after` at t = 1; an integrator beside it, so that the solver steps.
  std::filesystem::path math_diagram(const std::string& function, bool binary, double after) const {
    const std::filesystem::path p = path(function + ".xml");
    std::ofstream(p) << R"(<diagram name="domain">
  <block type="Step" name="s" time="1" initial="1" final=")" << after << R"("/>
  <block type="Constant" name="two" value="2"/>
  <block type="MathFunction" name="f" function=")" << function << R"("/>
  <block type="Integrator" name="x"/>
  <connect from="two" to="x"/>
)" << (binary ? "  <connect from=\"two\" to=\"f.u1\"/>\n  <connect from=\"s\" to=\"f.u2\"/>\n"
              : "  <connect from=\"s\" to=\"f.u\"/>\n")
                     << R"(  <log signal="f" as="f"/>
  <simulation t_end="2"/>
</diagram>
)";
    return p;
  }
};

TEST_F(HistoryBlocksCli, DomainErrorsNameTheBlockTheFunctionTheValueAndTheTime) {
  struct Case {
    const char* function;
    bool binary;
    double after;
    const char* says;
  };
  for (const Case& c : {Case{"log", false, 0, "(log of u = 0 is outside its domain u > 0)"},
                        Case{"log10", false, -1, "(log10 of u = -1 is outside its domain u > 0)"},
                        Case{"sqrt", false, -1, "(sqrt of u = -1 is outside its domain u >= 0)"},
                        Case{"reciprocal", false, 0, "(reciprocal of u = 0 is outside its domain u != 0)"},
                        Case{"mod", true, 0, "(mod of u1 = 2, u2 = 0 is outside its domain u2 != 0"},
                        Case{"rem", true, 0, "(rem of u1 = 2, u2 = 0 is outside its domain u2 != 0"}}) {
    const Result r = run({"run", math_diagram(c.function, c.binary, c.after).string(), "--out", path("y.csv").string()});
    EXPECT_EQ(r.code, 3) << c.function << ": " << r.out << r.err;
    const std::string text = r.out + r.err;
    EXPECT_NE(text.find("non-finite output 'f.y' " + std::string(c.says)), std::string::npos) << text;
    EXPECT_NE(text.find("at t = 1"), std::string::npos) << text;
  }
}

TEST_F(HistoryBlocksCli, PowOfANegativeBaseToAFractionalPowerIsAnError) {
  const std::filesystem::path p = path("pow.xml");
  std::ofstream(p) << R"(<diagram name="pow">
  <block type="Step" name="base" time="1" initial="1" final="-2"/>
  <block type="Constant" name="half" value="0.5"/>
  <block type="MathFunction" name="f" function="pow"/>
  <block type="Integrator" name="x"/>
  <connect from="base" to="f.u1"/>
  <connect from="half" to="f.u2"/>
  <connect from="half" to="x"/>
  <log signal="f" as="f"/>
  <simulation t_end="2"/>
</diagram>
)";
  const Result r = run({"run", p.string(), "--out", path("y.csv").string()});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("(pow of u1 = -2, u2 = 0.5 is outside its domain"), std::string::npos) << r.out << r.err;
}

TEST_F(HistoryBlocksCli, BlocksListsTheHistoryBlocksWithTheirParameters) {
  const Result r = run({"blocks"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* type : {"TransportDelay", "VariableTransportDelay", "Memory", "Backlash"})
    EXPECT_NE(r.out.find(type), std::string::npos) << type;
  EXPECT_NE(r.out.find("  delay = 1 [s] (scalar): dead time tau, > 0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  buffer_limit = 0 [-] (integer): the most history samples kept"), std::string::npos);
  EXPECT_NE(r.out.find("  max_delay = 1 [s] (scalar): longest delay kept; tau is clamped to [0, max_delay]"),
            std::string::npos);
  EXPECT_NE(r.out.find("  width = 1 [-] (scalar): deadband width w"), std::string::npos);
  // MathFunction's decision between an error and the IEEE result, where a user reads it.
  EXPECT_NE(r.out.find("Outside its domain, or where it overflows, the run fails (exit 3)"), std::string::npos);
}

TEST_F(HistoryBlocksCli, Rk4LongerThanTheDelayIsBadInput) {
  const std::filesystem::path p = path("rk4.xml");
  std::ofstream(p) << R"(<diagram name="rk4">
  <block type="Integrator" name="x" x0="1"/>
  <block type="TransportDelay" name="lag" delay="0.001" y0="1"/>
  <block type="Gain" name="minus" K="-1"/>
  <connect from="x" to="lag"/>
  <connect from="lag" to="minus"/>
  <connect from="minus" to="x"/>
  <log signal="x" as="x"/>
  <simulation t_end="1" solver="rk4" fixed_step="0.01"/>
</diagram>
)";
  const Result r = run({"run", p.string(), "--out", path("y.csv").string()});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("block 'lag' (TransportDelay): delay 0.001 s is shorter than rk4's fixed_step"),
            std::string::npos)
      << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("y.csv")));
}

}  // namespace
}  // namespace blocksim::cli_testing
