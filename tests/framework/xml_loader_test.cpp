// The XML loader: every error class by message and line, parameters and their
// scopes, subsystems, includes, --set overrides, logging and <simulation>.
#include "framework/loader/xml_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"
#include "tests/scratch_dir.h"

namespace blocksim {
namespace xml_loader_test {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Loads and compiles; returns the message of the InputError, or "" if none.
std::string error_of(const std::string& xml, const LoadOptions& options = {}, const std::string& file = "t.xml") {
  try {
    LoadedDiagram loaded = load_diagram_text(xml, file, options);
    compile(std::move(loaded.diagram));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every error reads `FILE:LINE: error: MESSAGE`: checks the file, the line and that
// the message contains `part`.
void expect_error(const std::string& xml, int line, const std::string& part, const LoadOptions& options = {}) {
  std::string what = error_of(xml, options);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(what, m, std::regex("t\\.xml:(\\d+): error: (.*)"))) << "got: '" << what << "'";
  EXPECT_EQ(std::stoi(m[1]), line) << what;
  EXPECT_THAT(m[2].str(), HasSubstr(part));
}

// Simulates a loaded diagram for a short time, returns the last row's value of `column`.
double final_value(LoadedDiagram loaded, const std::string& column) {
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o = loaded.simulation;
  o.t_end = 0.01;
  SimulationResult r = simulate(*model, o);
  EXPECT_FALSE(r.failure);
  return r.column(column).back();
}

using TempDir = testing::ScratchDir;

// --- error classes ------------------------------------------------------------

TEST(XmlErrors, MalformedXmlNamesTheLine) {
  expect_error(R"(<diagram name="m">
  <block type="Gain" name="g">
  <block type="Gain" name="h"/>
</diagram>
)", 2, "malformed XML: mismatched element (XMLElement name=block)");
}

TEST(XmlErrors, UnclosedAttributeIsMalformed) {
  expect_error("<diagram name=\"m\">\n\n  <block type=\"Gain name=\"g\"/>\n</diagram>\n", 3, "malformed XML");
}

TEST(XmlErrors, RootMustBeDiagram) {
  expect_error("<library>\n</library>\n", 1, "the root element must be <diagram>, got <library>");
}

TEST(XmlErrors, UnknownBlockTypeSuggestsNearNames) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c"/>
  <block type="Gian" name="g"/>
</diagram>)", 3, "block 'g': unknown block type 'Gian'");
  expect_error(R"(<diagram>
  <block type="Integrate" name="i"/>
</diagram>)", 2, "did you mean Integrator?");
}

TEST(XmlErrors, UnknownPortListsTheBlocksPorts) {
  const std::string head = R"(<diagram>
  <block type="Constant" name="c"/>
  <block type="Gain" name="g"/>
  <block type="Terminator" name="t"/>
  <connect from="g" to="t"/>
)";
  expect_error(head + "  <connect from=\"c\" to=\"g.v\"/>\n</diagram>", 6,
               "block 'g' (Gain) has no input port 'v' (inputs: u)");
  expect_error(head + "  <connect from=\"c.out\" to=\"g\"/>\n</diagram>", 6,
               "block 'c' (Constant) has no output port 'out' (outputs: y)");
  expect_error(head + "  <connect from=\"c\" to=\"nothing.u\"/>\n</diagram>", 6,
               "no block, subsystem or port named 'nothing' in diagram");
}

TEST(XmlErrors, BlockWithSeveralPortsMustBeNamed) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c"/>
  <block type="Sum" name="s"/>
  <connect from="c" to="s"/>
</diagram>)", 4, "block 's' has 2 input ports; name one as 's.PORT' (inputs: in1, in2)");
}

TEST(XmlErrors, DuplicateNameInTheSameLevel) {
  expect_error(R"(<diagram name="d">
  <block type="Constant" name="c"/>
  <block type="Gain" name="c"/>
</diagram>)", 3, "duplicate name 'c' in diagram 'd'");
  // A block and a subsystem instance share one namespace.
  expect_error(R"(<diagram name="d">
  <define name="Pass"><inport name="u"/><block type="Gain" name="g"/><connect from="u" to="g"/><outport name="y" from="g"/></define>
  <block type="Constant" name="p"/>
  <subsystem type="Pass" name="p"/>
</diagram>)", 4, "duplicate name 'p' in diagram 'd'");
}

TEST(XmlErrors, DuplicateNameInsideASubsystemIsReportedWithItsPath) {
  expect_error(R"(<diagram name="d">
  <define name="Twice">
    <block type="Constant" name="k"/>
    <block type="Constant" name="k"/>
  </define>
  <subsystem type="Twice" name="sub"/>
</diagram>)", 4, "duplicate name 'sub/k' in subsystem 'sub' (Twice)");
}

TEST(XmlErrors, MissingBlockParameterNamesItsUnitAndMeaning) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c"/>

  <block type="TransferFunction" name="tf" den="1, 1"/>
  <connect from="c" to="tf"/>
</diagram>)", 4, "block 'tf' (TransferFunction): missing required parameter 'num'");
}

TEST(XmlErrors, MissingParamValue) {
  expect_error(R"(<diagram>
  <parameters>
    <param name="a"/>
  </parameters>
</diagram>)", 3, "<param> needs a 'value' attribute");
}

TEST(XmlErrors, NonFiniteBlockParameter) {
  expect_error(R"(<diagram>
  <block type="Gain" name="g" K="1/0"/>
</diagram>)", 2, "block 'g' (Gain): parameter 'K' is not finite: '1/0' evaluates to inf");
}

TEST(XmlErrors, NonFiniteDiagramParameterPointsAtItsParam) {
  expect_error(R"xml(<diagram name="d">
  <parameters>
    <param name="a" value="1"/>
    <param name="b" value="ln(a - 1)"/>
  </parameters>
  <block type="Constant" name="c" value="b"/>
  <block type="Terminator" name="t"/>
  <connect from="c" to="t"/>
</diagram>)xml", 4, "parameter 'b' in diagram 'd' is not finite: 'ln(a - 1)' evaluates to -inf");
}

TEST(XmlErrors, UnknownNameInAnExpression) {
  expect_error(R"(<diagram>
  <block type="Gain" name="g" K="2*gain"/>
</diagram>)", 2, "block 'g' (Gain): parameter 'K': unknown name 'gain' in '2*gain'");
}

TEST(XmlErrors, SyntaxErrorInAnExpression) {
  expect_error(R"(<diagram>
  <parameters><param name="a" value="2*"/></parameters>
  <block type="Gain" name="g" K="a"/>
</diagram>)", 2, "parameter 'a' in diagram 't': cannot evaluate '2*': Unexpected end of expression");
}

TEST(XmlErrors, UnconnectedInputPointsAtItsBlock) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Terminator" name="t"/>
  <connect from="c" to="s.in1"/>
  <connect from="s" to="t"/>
</diagram>)", 3, "input 's.in2' of block 's' (Sum) is not connected; connect it or feed it a Constant");
}

TEST(XmlErrors, InputConnectedTwice) {
  expect_error(R"(<diagram>
  <block type="Constant" name="a"/>
  <block type="Constant" name="b"/>
  <block type="Terminator" name="t"/>
  <connect from="a" to="t"/>
  <connect from="b" to="t"/>
</diagram>)", 6, "input 't.u' is connected twice: from 'a.y' (line 5) and from 'b.y'");
}

TEST(XmlErrors, WidthMismatchPointsAtTheConnectionAndTheBlocksThatSetTheWidths) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c" value="1, 2, 3"/>
  <block type="TransferFunction" name="tf" num="1" den="1, 1"/>
  <connect from="c" to="tf"/>
</diagram>)", 4, "width mismatch: 'c.y' has width 3 (set by block 'c' (Constant) (line 2)) but input 'tf.u' takes "
                 "width 1 (set by block 'tf' (TransferFunction) (line 3))");
}

TEST(XmlErrors, UnequalSumInputsPointAtTheBlock) {
  expect_error(R"(<diagram>
  <block type="Constant" name="a" value="1, 2"/>
  <block type="Constant" name="b" value="1, 2, 3"/>
  <block type="Sum" name="s"/>
  <block type="Terminator" name="t"/>
  <connect from="a" to="s.in1"/>
  <connect from="b" to="s.in2"/>
  <connect from="s" to="t"/>
</diagram>)", 4, "block 's' (Sum): ");
}

TEST(XmlErrors, ParameterCycleNamesTheCycle) {
  expect_error(R"(<diagram>
  <parameters>
    <param name="a" value="b + 1"/>
    <param name="b" value="2*c"/>
    <param name="c" value="a"/>
    <param name="d" value="1"/>
  </parameters>
</diagram>)", 3, "parameters form a cycle: a -> b -> c -> a");
}

TEST(XmlErrors, SelfReferentialParameterIsACycle) {
  expect_error(R"(<diagram>
  <parameters>
    <param name="a" value="a + 1"/>
  </parameters>
</diagram>)", 3, "parameters form a cycle: a -> a");
}

TEST(XmlErrors, UnknownAttributeListsTheAllowedOnes) {
  expect_error(R"(<diagram>
  <block type="Constant" name="c"/>
  <block type="Terminator" name="t"/>
  <connect from="c" to="t" colour="red"/>
</diagram>)", 4, "unknown attribute 'colour' on <connect> (allowed: from, to)");
  expect_error(R"(<diagram>
  <simulation t_end="1" tend="2"/>
</diagram>)", 2, "unknown attribute 'tend' on <simulation>");
  expect_error(R"(<diagram nmae="x">
</diagram>)", 1, "unknown attribute 'nmae' on <diagram> (allowed: name, version, doc)");
  expect_error(R"(<diagram>
  <parameters>
    <param name="a" value="1" units="m"/>
  </parameters>
</diagram>)", 3, "unknown attribute 'units' on <param> (allowed: name, value, unit, doc)");
}

TEST(XmlErrors, UnknownBlockParameterListsTheBlocksParameters) {
  expect_error(R"(<diagram>
  <block type="Gain" name="g" k="2"/>
</diagram>)", 2, "block 'g' (Gain): unknown parameter 'k'; did you mean 'K'? (parameters: K)");
}

TEST(XmlErrors, UnknownSubsystemParameter) {
  expect_error(R"(<diagram>
  <define name="S"><parameters><param name="k" value="1"/></parameters></define>

  <subsystem type="S" name="s" K="2"/>
</diagram>)", 4, "subsystem 's' has no parameter 'K' (parameters: k)");
}

TEST(XmlErrors, UnknownElement) {
  expect_error(R"(<diagram>
  <blok type="Gain" name="g"/>
</diagram>)", 2, "unknown element <blok> in diagram");
}

TEST(XmlErrors, BlockTypeAndSubsystemTypeAreNotInterchangeable) {
  expect_error(R"(<diagram>
  <subsystem type="Gain" name="g"/>
</diagram>)", 2, "'Gain' is a block type: write <block type=\"Gain\" .../>");
  expect_error(R"(<diagram>
  <define name="S"/>
  <block type="S" name="s"/>
</diagram>)", 3, "'S' is a subsystem type: write <subsystem type=\"S\" .../>");
  expect_error(R"(<diagram>
  <subsystem type="Nope" name="s"/>
</diagram>)", 2, "unknown subsystem type 'Nope' (defined: none; include its file)");
}

TEST(XmlErrors, UnconnectedSubsystemInputPointsAtTheInstance) {
  expect_error(R"(<diagram>
  <define name="Pass">
    <inport name="u"/>
    <block type="Gain" name="g"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>
  <subsystem type="Pass" name="p"/>
  <block type="Terminator" name="t"/>
  <connect from="p" to="t"/>
</diagram>)", 8, "subsystem input 'p.u' is not connected");
}

TEST(XmlErrors, BadSimulationValue) {
  expect_error(R"(<diagram>
  <simulation t_end="T"/>
</diagram>)", 2, "<simulation> t_end: unknown name 'T' in 'T'");
}

TEST(XmlErrors, WrongVersion) {
  expect_error("<diagram version=\"2\">\n</diagram>", 1, "unsupported diagram version '2'");
}

// --- --set --------------------------------------------------------------------

const char* kSetDiagram = R"(<diagram name="d">
  <parameters>
    <param name="K" value="2"/>
    <param name="K2" value="K*K"/>
  </parameters>
  <define name="Scale">
    <parameters><param name="k" value="10"/></parameters>
    <inport name="u"/>
    <block type="Gain" name="g" K="k"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>
  <block type="Constant" name="c" value="K2"/>
  <subsystem type="Scale" name="s"/>
  <connect from="c" to="s"/>
  <log signal="s" as="y"/>
</diagram>)";

TEST(XmlSet, TopLevelOverrideReachesDependentParameters) {
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kSetDiagram, "t.xml"), "y"), 40.0);
  LoadOptions o;
  o.overrides = {{"K", "3"}};
  LoadedDiagram loaded = load_diagram_text(kSetDiagram, "t.xml", o);
  ASSERT_EQ(loaded.parameters.size(), 2u);
  EXPECT_EQ(loaded.parameters[0].text, "3");
  EXPECT_DOUBLE_EQ(loaded.parameters[1].value, 9.0);
  EXPECT_DOUBLE_EQ(final_value(std::move(loaded), "y"), 90.0);
}

TEST(XmlSet, OverrideMayBeAnExpressionOverOtherParameters) {
  LoadOptions o;
  o.overrides = {{"K2", "K + 1"}, {"s/k", "0.5*K"}};
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kSetDiagram, "t.xml", o), "y"), 3.0 * 1.0);
}

TEST(XmlSet, SubsystemOverrideByPath) {
  LoadOptions o;
  o.overrides = {{"s/k", "-1"}};
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kSetDiagram, "t.xml", o), "y"), -4.0);
}

TEST(XmlSet, UnknownNameIsAnErrorListingTheParameters) {
  LoadOptions o;
  o.overrides = {{"Q", "1"}};
  EXPECT_EQ(error_of(kSetDiagram, o),
            "t.xml: error: override Q: diagram 'd' has no parameter 'Q' (parameters: K, K2; subsystem instances, "
            "for PATH/NAME: s)");
  o.overrides = {{"s/kk", "1"}};
  EXPECT_EQ(error_of(kSetDiagram, o),
            "t.xml: error: override s/kk: subsystem 's' (Scale) has no parameter 'kk'; did you mean 's/k'? "
            "(parameters: k)");
  o.overrides = {{"nosuch/k", "1"}};
  EXPECT_EQ(error_of(kSetDiagram, o),
            "t.xml: error: override nosuch/k: no subsystem instance 'nosuch'; did you mean 's/k'? (instances: s)");
}

// The nearest names come from every scope, closest first: a wrong case, a typo, a
// subsystem's parameter set without its path (tests/tools/cli_test.cpp).
TEST(XmlSet, UnknownNameSuggestsTheNearestParametersAnywhere) {
  LoadOptions o;
  o.overrides = {{"k", "1"}};
  EXPECT_EQ(error_of(kSetDiagram, o),
            "t.xml: error: override k: diagram 'd' has no parameter 'k'; did you mean 'K'? "
            "(parameters: K, K2; subsystem instances, for PATH/NAME: s)");
  o.overrides = {{"K", "2"}, {"s/K2", "1"}};
  EXPECT_THAT(error_of(kSetDiagram, o), HasSubstr("override s/K2: subsystem 's' (Scale) has no parameter 'K2'; "
                                                  "did you mean 's/k'?"));
}

TEST(XmlSet, BadOverrideValueSaysItWasOverridden) {
  LoadOptions o;
  o.overrides = {{"K", "2*"}};
  std::string what = error_of(kSetDiagram, o);
  EXPECT_THAT(what, HasSubstr("error: parameter 'K' in diagram 'd' (set by override): cannot evaluate '2*'"));
}

// The command line passes its option name, so its messages name it (the loader itself
// knows no command line).
TEST(XmlSet, MessagesNameWhereTheOverridesCameFrom) {
  LoadOptions o;
  o.overrides_origin = "--set";
  o.overrides = {{"K", "2*"}};
  EXPECT_THAT(error_of(kSetDiagram, o), HasSubstr("error: parameter 'K' in diagram 'd' (set by --set): cannot evaluate"));
  o.overrides = {{"Q", "1"}};
  EXPECT_THAT(error_of(kSetDiagram, o), HasSubstr("t.xml: error: --set Q: diagram 'd' has no parameter 'Q'"));
}

// An override written in a file (a parameter file's <param>) is reported at its line
// there, whether its value is bad or its name unknown; the others keep the origin.
TEST(XmlSet, OverridesFromAFileAreReportedAtTheirLine) {
  LoadOptions o;
  o.overrides_origin = "--set";
  o.overrides = {{"K", "2*"}};
  o.override_locations = {{"K", {"p.xml", 4}}};
  EXPECT_THAT(error_of(kSetDiagram, o),
              HasSubstr("p.xml:4: error: parameter 'K' in diagram 'd' (set by the parameter file): cannot evaluate '2*'"));
  o.overrides = {{"K", "2"}, {"K2", "3*"}};
  EXPECT_THAT(error_of(kSetDiagram, o), HasSubstr("error: parameter 'K2' in diagram 'd' (set by --set)"));
  EXPECT_THAT(error_of(kSetDiagram, o), ::testing::Not(HasSubstr("p.xml")));
  o.overrides = {{"s/kk", "1"}};
  o.override_locations = {{"s/kk", {"p.xml", 7}}};
  EXPECT_THAT(error_of(kSetDiagram, o),
              HasSubstr("p.xml:7: error: parameter file: s/kk: subsystem 's' (Scale) has no parameter 'kk'"));
}

// --- parameters and scopes ----------------------------------------------------

TEST(XmlParameters, ConstantsAndVectors) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <parameters>
    <param name="half_turn" value="pi" unit="rad"/>
    <param name="euler" value="e"/>
    <param name="r" value="2"/>
  </parameters>
  <block type="Constant" name="a" value="half_turn, euler, r^2"/>
  <block type="Constant" name="b" value="[1, 2*r, 3]"/>
  <block type="Integrator" name="i" upper="inf" lower="-inf"/>
  <block type="Constant" name="z" value="0"/>
  <connect from="z" to="i"/>
  <log signal="a" as="a"/>
  <log signal="b" as="b"/>
</diagram>)", "t.xml");
  ASSERT_EQ(loaded.parameters.size(), 3u);
  EXPECT_EQ(loaded.parameters[0].unit, "rad");
  EXPECT_DOUBLE_EQ(loaded.parameters[0].value, M_PI);
  EXPECT_DOUBLE_EQ(loaded.parameters[1].value, M_E);
  auto model = compile(std::move(loaded.diagram));
  EXPECT_THAT(model->log_columns(), ElementsAre("a[1]", "a[2]", "a[3]", "b[1]", "b[2]", "b[3]"));
  SimulationOptions o;
  o.t_end = 0.002;
  SimulationResult r = simulate(*model, o);
  EXPECT_DOUBLE_EQ(r.column("a[1]")[0], M_PI);
  EXPECT_DOUBLE_EQ(r.column("a[2]")[0], M_E);
  EXPECT_DOUBLE_EQ(r.column("a[3]")[0], 4.0);
  EXPECT_DOUBLE_EQ(r.column("b[2]")[0], 4.0);
}

// A diagram parameter named like a built-in constant is that parameter wherever it
// is used: in other parameters, in block parameters, in subsystem instances.
TEST(XmlParameters, ParametersShadowPiAndE) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <parameters>
    <param name="e" value="0.8" unit="-"/>
    <param name="pi" value="3"/>
    <param name="twice_e" value="2*e"/>
  </parameters>
  <define name="Scale">
    <parameters><param name="k" value="e"/></parameters>
    <inport name="u"/>
    <block type="Gain" name="g" K="k*pi"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>
  <block type="Constant" name="c" value="e"/>
  <block type="Constant" name="d" value="e, pi, -e"/>
  <subsystem type="Scale" name="s"/>
  <connect from="c" to="s"/>
  <log signal="s" as="y"/>
  <log signal="d" as="d"/>
</diagram>)", "t.xml");
  ASSERT_EQ(loaded.parameters.size(), 3u);
  EXPECT_EQ(loaded.parameters[0].value, 0.8);
  EXPECT_EQ(loaded.parameters[1].value, 3.0);
  EXPECT_EQ(loaded.parameters[2].value, 1.6);
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o;
  o.t_end = 0.002;
  SimulationResult r = simulate(*model, o);
  EXPECT_DOUBLE_EQ(r.column("y")[0], 0.8 * 0.8 * 3.0);
  EXPECT_EQ(r.column("d[1]")[0], 0.8);
  EXPECT_EQ(r.column("d[2]")[0], 3.0);
  EXPECT_EQ(r.column("d[3]")[0], -0.8);
}

// Fcn's expression reads the parameters of its scope: the subsystem's, then the
// diagram's; an unknown name names the file, line, block and parameter.
TEST(XmlParameters, FcnExpressionsReadTheParametersInScope) {
  const char* xml = R"(<diagram name="d">
  <parameters>
    <param name="K" value="2"/>
    <param name="x0" value="0.5"/>
  </parameters>
  <define name="Shift">
    <parameters><param name="offset" value="10*x0"/></parameters>
    <inport name="u"/>
    <block type="Fcn" name="f" expr="u + offset + K"/>
    <connect from="u" to="f"/>
    <outport name="y" from="f"/>
  </define>
  <block type="Constant" name="c" value="3"/>
  <block type="Fcn" name="f" expr="K*u^2 + x0"/>
  <subsystem type="Shift" name="s" offset="K*100"/>
  <connect from="c" to="f, s"/>
  <log signal="f" as="y"/>
  <log signal="s" as="z"/>
</diagram>)";
  LoadedDiagram loaded = load_diagram_text(xml, "t.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o;
  o.t_end = 0.002;
  SimulationResult r = simulate(*model, o);
  EXPECT_DOUBLE_EQ(r.column("y")[0], 2 * 9 + 0.5);
  EXPECT_DOUBLE_EQ(r.column("z")[0], 3 + 200 + 2);
  LoadOptions set;
  set.overrides = {{"K", "1"}, {"s/offset", "x0"}};
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(xml, "t.xml", set), "z"), 3 + 0.5 + 1);
  expect_error(R"(<diagram name="d">
  <parameters><param name="K" value="2"/></parameters>
  <block type="Constant" name="c" value="3"/>
  <block type="Fcn" name="f" expr="K*u + Kx"/>
  <connect from="c" to="f"/>
</diagram>)", 4, "block 'f' (Fcn): parameter 'expr': cannot compile 'K*u + Kx': unknown name 'Kx'");
}

TEST(XmlParameters, ParametersMayBeUsedBeforeTheyAreDefined) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <parameters>
    <param name="area" value="pi*d^2/4" unit="m^2"/>
    <param name="d" value="0.02" unit="m"/>
  </parameters>
</diagram>)", "t.xml");
  EXPECT_DOUBLE_EQ(loaded.parameters[0].value, M_PI * 0.02 * 0.02 / 4);
  EXPECT_EQ(loaded.parameters[0].text, "pi*d^2/4");
}

// Two levels of subsystems with parameters passed down:
//   top G = 3; outer m = G + 1 = 4 (given at the instance, evaluated at the top);
//   inner k = m*G = 12 (given at the instance inside Outer, evaluated in outer's
//   scope), bias = k*10 = 120 (a default, evaluated in inner's own scope);
//   Inner also declares its own m = 100, which the instance attribute k="m*G" must
//   not see: y = 1*k + bias = 132.
const char* kNested = R"(<diagram name="nest">
  <parameters><param name="G" value="3"/></parameters>
  <define name="Inner">
    <parameters>
      <param name="k" value="1"/>
      <param name="bias" value="k*10"/>
      <param name="m" value="100"/>
    </parameters>
    <inport name="u"/>
    <block type="Gain" name="g" K="k"/>
    <block type="Constant" name="b" value="bias"/>
    <block type="Sum" name="s" signs="++"/>
    <connect from="u" to="g"/>
    <connect from="g" to="s.in1"/>
    <connect from="b" to="s.in2"/>
    <outport name="y" from="s"/>
    <log signal="g" as="gain_out"/>
  </define>
  <define name="Outer">
    <parameters><param name="m" value="2"/></parameters>
    <inport name="u"/>
    <subsystem type="Inner" name="inner" k="m*G"/>
    <connect from="u" to="inner.u"/>
    <outport name="y" from="inner.y"/>
  </define>
  <block type="Constant" name="c" value="1"/>
  <subsystem type="Outer" name="outer" m="G+1"/>
  <connect from="c" to="outer.u"/>
  <log signal="outer.y" as="y"/>
</diagram>)";

TEST(XmlSubsystems, NestedTwoDeepFlattensWithHierarchicalNames) {
  LoadedDiagram loaded = load_diagram_text(kNested, "t.xml");
  std::vector<std::string> paths;
  for (const auto& b : loaded.diagram.blocks()) paths.push_back(b.path);
  EXPECT_THAT(paths, ElementsAre("c", "outer/inner/g", "outer/inner/b", "outer/inner/s"));
  // The subsystem's log is prefixed with its path.
  std::vector<std::string> logs;
  for (const auto& l : loaded.diagram.logs()) logs.push_back(l.column);
  EXPECT_THAT(logs, ElementsAre("outer/inner/gain_out", "y"));
  EXPECT_EQ(loaded.diagram.name(), "nest");
}

TEST(XmlSubsystems, ParametersPassDownTwoLevels) {
  LoadedDiagram loaded = load_diagram_text(kNested, "t.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o;
  o.t_end = 0.001;
  SimulationResult r = simulate(*model, o);
  EXPECT_DOUBLE_EQ(r.column("outer/inner/gain_out")[0], 12.0);
  EXPECT_DOUBLE_EQ(r.column("y")[0], 132.0);
}

TEST(XmlSubsystems, SetReachesEveryLevel) {
  LoadOptions o;
  o.overrides = {{"G", "1"}};  // m = 2, k = 2, bias = 20
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kNested, "t.xml", o), "y"), 22.0);
  o.overrides = {{"outer/m", "5"}};  // k = 15, bias = 150
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kNested, "t.xml", o), "y"), 165.0);
  o.overrides = {{"outer/inner/k", "7"}};  // bias = 70
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kNested, "t.xml", o), "y"), 77.0);
  o.overrides = {{"outer/inner/bias", "0"}};
  EXPECT_DOUBLE_EQ(final_value(load_diagram_text(kNested, "t.xml", o), "y"), 12.0);
}

TEST(XmlSubsystems, UnknownNamesAreLookedUpInEnclosingScopes) {
  // Inside Uses, `G` is not a parameter of its own: the instance's enclosing scope has it.
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <parameters><param name="G" value="7"/></parameters>
  <define name="Uses">
    <block type="Constant" name="c" value="G"/>
    <outport name="y" from="c"/>
  </define>
  <subsystem type="Uses" name="u"/>
  <log signal="u" as="y"/>
</diagram>)", "t.xml");
  EXPECT_DOUBLE_EQ(final_value(std::move(loaded), "y"), 7.0);
}

TEST(XmlSubsystems, SubsystemPortsConnectByName) {
  // A two-input subsystem: ports named "sub.port"; fan-out with "a, b".
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <define name="Diff">
    <inport name="plus"/>
    <inport name="minus"/>
    <block type="Sum" name="s" signs="+-"/>
    <connect from="plus" to="s.in1"/>
    <connect from="minus" to="s.in2"/>
    <outport name="y" from="s"/>
  </define>
  <block type="Constant" name="three" value="3"/>
  <block type="Constant" name="one" value="1"/>
  <subsystem type="Diff" name="d1"/>
  <subsystem type="Diff" name="d2"/>
  <connect from="three" to="d1.plus, d2.minus"/>
  <connect from="one" to="d1.minus, d2.plus"/>
  <log signal="d1.y" as="a"/>
  <log signal="d2" as="b"/>
</diagram>)", "t.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o;
  o.t_end = 0.001;
  SimulationResult r = simulate(*model, o);
  EXPECT_DOUBLE_EQ(r.column("a")[0], 2.0);
  EXPECT_DOUBLE_EQ(r.column("b")[0], -2.0);
}

TEST(XmlSubsystems, SubsystemWithSeveralInputsMustBeNamed) {
  expect_error(R"(<diagram>
  <define name="Two"><inport name="a"/><inport name="b"/></define>
  <block type="Constant" name="c"/>
  <subsystem type="Two" name="t"/>
  <connect from="c" to="t"/>
</diagram>)", 5, "subsystem 't' has 2 inputs; name one as 't.PORT' (inputs: a, b)");
  expect_error(R"(<diagram>
  <define name="Two"><inport name="a"/><inport name="b"/></define>
  <block type="Constant" name="c"/>
  <subsystem type="Two" name="t"/>
  <connect from="c" to="t.x"/>
</diagram>)", 5, "subsystem 't' (Two) has no input 'x' (inputs: a, b)");
}

TEST(XmlSubsystems, RecursiveDefinitionIsAnError) {
  expect_error(R"(<diagram>
  <define name="Loop">
    <subsystem type="Loop" name="again"/>
  </define>
  <subsystem type="Loop" name="l"/>
</diagram>)", 3, "subsystem type 'Loop' contains itself");
}

// --- logging and <simulation> -------------------------------------------------

TEST(XmlLogging, WithoutLogEveryOutputIsLogged) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <block type="Sine" name="src"/>
  <block type="Gain" name="g" K="2"/>
  <connect from="src.y" to="g"/>
  <block type="Terminator" name="t"/>
  <connect from="src.dy" to="t"/>
</diagram>)", "t.xml");
  auto model = compile(std::move(loaded.diagram));
  EXPECT_THAT(model->log_columns(), ElementsAre("src.y", "src.dy", "g.y"));
}

TEST(XmlLogging, ColumnDefaultsToTheSignalText) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <block type="Sine" name="src"/>
  <log signal="src.dy"/>
</diagram>)", "t.xml");
  auto model = compile(std::move(loaded.diagram));
  EXPECT_THAT(model->log_columns(), ElementsAre("src.dy"));
}

TEST(XmlLogging, DuplicateColumnIsAnError) {
  expect_error(R"(<diagram>
  <block type="Sine" name="src"/>
  <log signal="src.y" as="x"/>
  <log signal="src.dy" as="x"/>
</diagram>)", 4, "duplicate log column 'x'");
}

TEST(XmlSimulation, AttributesAreExpressionsOverParameters) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <parameters><param name="T" value="2"/></parameters>
  <simulation t_start="0.5" t_end="3*T" solver="cvode-adams" rtol="1e-7" atol="1e-9"
              output_interval="T/100" max_step="0.1" fixed_step="1e-5" max_steps="1000"/>
</diagram>)", "t.xml");
  const SimulationOptions& s = loaded.simulation;
  EXPECT_DOUBLE_EQ(s.t0, 0.5);
  EXPECT_DOUBLE_EQ(s.t_end, 6.0);
  EXPECT_EQ(s.solver.method, SolverMethod::CvodeAdams);
  EXPECT_DOUBLE_EQ(s.solver.rtol, 1e-7);
  EXPECT_DOUBLE_EQ(s.solver.atol, 1e-9);
  EXPECT_DOUBLE_EQ(s.output_interval, 0.02);
  EXPECT_DOUBLE_EQ(s.solver.max_step, 0.1);
  EXPECT_DOUBLE_EQ(s.solver.fixed_step, 1e-5);
  EXPECT_EQ(s.solver.max_steps, 1000);
}

TEST(XmlSimulation, DefaultsWithoutSimulationElement) {
  LoadedDiagram loaded = load_diagram_text("<diagram/>", "t.xml");
  EXPECT_DOUBLE_EQ(loaded.simulation.t0, 0.0);
  EXPECT_DOUBLE_EQ(loaded.simulation.t_end, 10.0);
  EXPECT_DOUBLE_EQ(loaded.simulation.output_interval, 1e-3);
  EXPECT_EQ(loaded.simulation.solver.method, SolverMethod::Auto);  // cvode-bdf, or ida for a diagram with loops
  EXPECT_DOUBLE_EQ(loaded.simulation.solver.rtol, 1e-6);
  EXPECT_EQ(loaded.diagram.name(), "t");  // the file's stem when <diagram> has no name
}

TEST(XmlSimulation, OutputTimesList) {
  LoadedDiagram loaded = load_diagram_text(R"(<diagram>
  <simulation t_end="40" output_times="0.4, 4, 40"/>
</diagram>)", "t.xml");
  EXPECT_THAT(loaded.simulation.output_times, ElementsAre(0.4, 4.0, 40.0));
}

TEST(XmlSimulation, OnlyOneSimulationElement) {
  expect_error(R"(<diagram>
  <simulation t_end="1"/>
  <simulation t_end="2"/>
</diagram>)", 3, "more than one <simulation>");
}

// --- files and includes -------------------------------------------------------

const char* kPassLibrary = R"(<library>
  <define name="%s">
    <parameters><param name="k" value="%s"/></parameters>
    <inport name="u"/>
    <block type="Gain" name="g" K="k"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>
%s</library>
)";

std::string library(const std::string& type, const std::string& k, const std::string& includes = "") {
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer, kPassLibrary, type.c_str(), k.c_str(), includes.c_str());
  return buffer;
}

TEST(XmlIncludes, RelativePathsResolveFromTheIncludingFile) {
  TempDir dir;
  // top.xml -> lib/a.xml -> lib/b.xml ("b.xml", beside a.xml) and ../shared/c.xml.
  dir.write("lib/a.xml", library("A", "2", "  <include file=\"b.xml\"/>\n  <include file=\"../shared/c.xml\"/>\n"));
  dir.write("lib/b.xml", library("B", "3"));
  dir.write("shared/c.xml", library("C", "5"));
  fs::path top = dir.write("top.xml", R"(<diagram name="top">
  <include file="lib/a.xml"/>
  <block type="Constant" name="one"/>
  <subsystem type="A" name="a"/>
  <subsystem type="B" name="b"/>
  <subsystem type="C" name="c"/>
  <connect from="one" to="a"/>
  <connect from="a" to="b"/>
  <connect from="b" to="c"/>
  <log signal="c" as="y"/>
</diagram>)");
  LoadedDiagram loaded = load_diagram(top.string());
  EXPECT_EQ(loaded.file, top.string());
  EXPECT_DOUBLE_EQ(final_value(std::move(loaded), "y"), 30.0);
}

TEST(XmlIncludes, ErrorInAnIncludedFileNamesThatFileAndLine) {
  TempDir dir;
  dir.write("lib/bad.xml", "<library>\n  <define name=\"Bad\">\n    <block type=\"Nope\" name=\"n\"/>\n  </define>\n</library>\n");
  fs::path top = dir.write("top.xml", "<diagram>\n  <include file=\"lib/bad.xml\"/>\n  <subsystem type=\"Bad\" name=\"b\"/>\n</diagram>\n");
  try {
    load_diagram(top.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir.path() / "lib/bad.xml").string() + ":3: error: block 'b/n': unknown block type 'Nope' (`blocksim blocks` lists them)");
  }
}

TEST(XmlIncludes, MissingIncludeNamesTheIncludingLine) {
  TempDir dir;
  fs::path top = dir.write("top.xml", "<diagram>\n\n  <include file=\"nope.xml\"/>\n</diagram>\n");
  try {
    load_diagram(top.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), top.string() + ":3: error: cannot open '" + (dir.path() / "nope.xml").string() +
                                         "': no such file");
  }
}

TEST(XmlIncludes, IncludeCycleIsReportedWithTheChain) {
  TempDir dir;
  dir.write("one.xml", library("One", "1", "  <include file=\"two.xml\"/>\n"));
  dir.write("two.xml", library("Two", "1", "  <include file=\"one.xml\"/>\n"));
  fs::path top = dir.write("top.xml", "<diagram>\n  <include file=\"one.xml\"/>\n</diagram>\n");
  try {
    load_diagram(top.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string one = (dir.path() / "one.xml").string(), two = (dir.path() / "two.xml").string();
    EXPECT_EQ(std::string(e.what()), two + ":9: error: include cycle: " + one + " -> " + two + " -> " + one);
  }
}

TEST(XmlIncludes, IncludingTheDiagramItselfIsACycle) {
  TempDir dir;
  fs::path top = dir.write("top.xml", "<diagram>\n  <include file=\"top.xml\"/>\n</diagram>\n");
  try {
    load_diagram(top.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), top.string() + ":2: error: include cycle: " + top.string() + " -> " + top.string());
  }
}

TEST(XmlIncludes, SameLibraryIncludedTwiceIsReadOnce) {
  TempDir dir;
  dir.write("lib.xml", library("Four", "4"));
  dir.write("other.xml", "<library>\n  <include file=\"lib.xml\"/>\n</library>\n");
  fs::path top = dir.write("top.xml", R"(<diagram>
  <include file="lib.xml"/>
  <include file="other.xml"/>
  <block type="Constant" name="one"/>
  <subsystem type="Four" name="p"/>
  <connect from="one" to="p"/>
  <log signal="p" as="y"/>
</diagram>)");
  EXPECT_DOUBLE_EQ(final_value(load_diagram(top.string()), "y"), 4.0);
}

TEST(XmlIncludes, IncludedFileMustBeALibrary) {
  TempDir dir;
  dir.write("d.xml", "<diagram>\n</diagram>\n");
  fs::path top = dir.write("top.xml", "<diagram>\n  <include file=\"d.xml\"/>\n</diagram>\n");
  try {
    load_diagram(top.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "d.xml").string() + ":1: error: an included file's root element must be <library>");
  }
}

TEST(XmlFiles, MissingDiagramFile) {
  EXPECT_THAT([] { load_diagram("/nonexistent/x.xml"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("cannot open '/nonexistent/x.xml': no such file")));
}

}  // namespace
}  // namespace blocksim
