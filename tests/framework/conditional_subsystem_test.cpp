// Enabled and triggered subsystems (framework/model/conditional_layout.h) against
// hand-computed answers: an integrator of a constant that integrates only while its
// enable is positive (held and reset states and outputs), sample and hold of a sine
// and of the time at trigger edges, switching between two controllers, the
// analytic Jacobian of a sleeping group, and the loader's and compiler's refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "framework/jacobian/analytic_jacobian.h"
#include "framework/jacobian/jacobian_sparsity.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "framework/simulation/simulator.h"

namespace blocksim {
namespace conditional_subsystem_test {

using ::testing::HasSubstr;

// The row at time t (an output time of the grid).
double at(const SimulationResult& r, const std::string& column, double t) {
  const std::vector<double> time = r.column("time"), values = r.column(column);
  for (size_t i = 0; i < time.size(); ++i)
    if (std::abs(time[i] - t) < 1e-9) return values[i];
  ADD_FAILURE() << "no row at t = " << t;
  return NAN;
}

SimulationResult run_xml(const std::string& xml, bool analytic = false) {
  LoadedDiagram loaded = load_diagram_text(xml, "t.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o = loaded.simulation;
  if (analytic) o.solver.jacobian = JacobianKind::Analytic;
  SimulationResult r = simulate(*model, o);
  EXPECT_FALSE(r.failure) << *r.failure;
  return r;
}

// The body of a definition that integrates 1: y = t while it runs.
const std::string kIntegrateOne = R"(
    <block type="Constant" name="one" value="1"/>
    <block type="Integrator" name="x"/>
    <connect from="one" to="x"/>
    <outport name="y" from="x"/>
  </define>)";

// A definition that passes u through: sample and hold where it runs.
const std::string kHold = R"(  <define name="Hold">
    <inport name="u"/>
    <block type="Gain" name="g" K="1"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>)";

// An integrator of 1 inside a subsystem enabled by `enable`; y its output, seen
// through the subsystem's outport.
std::string enabled_integrator(const std::string& enable_block, const std::string& attributes) {
  return R"(<diagram name="e">
  <define name="Acc">
)" + kIntegrateOne + R"(
  )" + enable_block + R"(
  <subsystem type="Acc" name="acc" enable=")" + std::string(enable_block.find("Sine") != std::string::npos ? "en.y" : "en") + R"(" )" + attributes + R"(/>
  <log signal="acc.y" as="y"/>
  <simulation t_end="4" rtol="1e-9" atol="1e-12" output_interval="0.25"/>
</diagram>)";
}

// enable: a pulse high on [0.5, 1.5) and [2.5, 3.5). Enabled time up to t, held or
// reset as configured, at hand-computed times.
const std::string kPulse = R"(<block type="Pulse" name="en" period="2" duty="0.5" delay="0.5"/>)";

TEST(EnabledSubsystem, HeldStatesAndOutputsIntegrateOnlyWhileEnabled) {
  for (bool analytic : {false, true}) {
    SimulationResult r = run_xml(enabled_integrator(kPulse, ""), analytic);
    EXPECT_NEAR(at(r, "y", 0.25), 0.0, 1e-9);
    EXPECT_NEAR(at(r, "y", 1.0), 0.5, 1e-9);
    EXPECT_NEAR(at(r, "y", 2.0), 1.0, 1e-9);  // held while disabled
    EXPECT_NEAR(at(r, "y", 3.0), 1.5, 1e-9);  // resumes from the held state
    EXPECT_NEAR(at(r, "y", 4.0), 2.0, 1e-9);
  }
}

TEST(EnabledSubsystem, ResetStatesRestartFromTheInitialValueAtEachEnable) {
  SimulationResult r = run_xml(enabled_integrator(kPulse, R"(states="reset")"));
  EXPECT_NEAR(at(r, "y", 1.0), 0.5, 1e-9);
  EXPECT_NEAR(at(r, "y", 2.0), 1.0, 1e-9);  // outputs held
  EXPECT_NEAR(at(r, "y", 3.0), 0.5, 1e-9);  // 0 again at 2.5
  EXPECT_NEAR(at(r, "y", 4.0), 1.0, 1e-9);
}

TEST(EnabledSubsystem, ResetOutputsReturnToTheInitialOutputWhileDisabled) {
  SimulationResult r = run_xml(enabled_integrator(kPulse, R"(outputs="reset")"));
  EXPECT_NEAR(at(r, "y", 1.0), 0.5, 1e-9);
  EXPECT_NEAR(at(r, "y", 2.0), 0.0, 1e-9);  // the initial output, 0
  EXPECT_NEAR(at(r, "y", 3.0), 1.5, 1e-9);  // the state was held
  EXPECT_NEAR(at(r, "y", 4.0), 0.0, 1e-9);
  SimulationResult both = run_xml(enabled_integrator(kPulse, R"(outputs="reset" states="reset" initial_output="-1")"));
  EXPECT_NEAR(at(both, "y", 0.25), -1.0, 1e-9);  // before the first enable
  EXPECT_NEAR(at(both, "y", 2.0), -1.0, 1e-9);
  EXPECT_NEAR(at(both, "y", 3.0), 0.5, 1e-9);
}

// enable = sin(pi t): positive on (0, 1), (2, 3). The switches are located crossings,
// not samples: the events sit at t = 1, 2, 3 to the solver's root tolerance, and the
// state is exact there.
TEST(EnabledSubsystem, EnablingAndDisablingAreLocatedCrossings) {
  SimulationResult r = run_xml(enabled_integrator(R"(<block type="Sine" name="en" frequency="0.5"/>)", ""));
  EXPECT_NEAR(at(r, "y", 1.5), 1.0, 1e-8);
  EXPECT_NEAR(at(r, "y", 2.5), 1.5, 1e-8);
  EXPECT_NEAR(at(r, "y", 4.0), 2.0, 1e-8);
  std::vector<double> times;
  for (const auto& e : r.events)
    if (e.block == "acc/enable") times.push_back(e.time);
  ASSERT_EQ(times.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(times[k], k + 1.0, 1e-9);
}

TEST(EnabledSubsystem, NestedGroupsRunOnlyWhileBothAreEnabled) {
  const std::string xml = R"(<diagram name="n">
  <define name="Inner">
)" + kIntegrateOne + R"(
  <define name="Outer">
    <inport name="e2"/>
    <subsystem type="Inner" name="in" enable="e2"/>
    <outport name="y" from="in.y"/>
  </define>
  <block type="Step" name="e1" time="1" initial="1" final="-1"/>
  <block type="Step" name="e2" time="0.5" initial="-1" final="1"/>
  <subsystem type="Outer" name="out" enable="e1"/>
  <connect from="e2" to="out.e2"/>
  <log signal="out.y" as="y"/>
  <simulation t_end="2" rtol="1e-9" output_interval="0.25"/>
</diagram>)";
  SimulationResult r = run_xml(xml);
  EXPECT_NEAR(at(r, "y", 0.5), 0.0, 1e-9);
  EXPECT_NEAR(at(r, "y", 0.75), 0.25, 1e-9);
  EXPECT_NEAR(at(r, "y", 2.0), 0.5, 1e-9);  // both on only on [0.5, 1)
}

// A triggered subsystem samples sin(t) at the edges of a square wave of period 1
// (high on [k, k + 0.5)) and holds it; 0 before its first trigger. An integrator
// outside gives the run a state to integrate.
std::string sample_and_hold(const std::string& trigger_type) {
  return R"(<diagram name="sh">
)" + kHold + R"(
  <block type="Sine" name="s" frequency="0.15915494309189535"/>
  <block type="Square" name="clk" frequency="1"/>
  <block type="Integrator" name="i"/>
  <subsystem type="Hold" name="sh" trigger="clk" trigger_type=")" + trigger_type + R"("/>
  <connect from="s.y" to="sh.u"/>
  <connect from="clk" to="i"/>
  <log signal="sh.y" as="y"/>
  <simulation t_end="4" rtol="1e-8" output_interval="0.125"/>
</diagram>)";
}

TEST(TriggeredSubsystem, SamplesAtRisingFallingOrEitherEdges) {
  SimulationResult rising = run_xml(sample_and_hold("rising"));
  EXPECT_NEAR(at(rising, "y", 0.75), 0.0, 1e-12);  // no trigger at the start
  for (double t : {1.0, 1.375, 1.875, 2.5, 3.125, 3.875}) EXPECT_NEAR(at(rising, "y", t), std::sin(std::floor(t)), 1e-9) << t;
  SimulationResult falling = run_xml(sample_and_hold("falling"));
  EXPECT_NEAR(at(falling, "y", 0.25), 0.0, 1e-12);
  for (double t : {0.5, 0.875, 1.25, 2.625, 3.375})
    EXPECT_NEAR(at(falling, "y", t), std::sin(std::floor(t - 0.5) + 0.5), 1e-9) << t;
  SimulationResult either = run_xml(sample_and_hold("either"));
  for (double t : {0.625, 1.0, 1.25, 1.5, 2.875, 3.25})
    EXPECT_NEAR(at(either, "y", t), std::sin(std::floor(2 * t) / 2), 1e-9) << t;
}

// The trigger is a smooth signal, sin(pi t), rising through 0 at t = 2, 4; the
// subsystem samples the time: the held value is the located crossing time.
TEST(TriggeredSubsystem, HoldsTheTimeOfTheLocatedCrossing) {
  const std::string xml = R"(<diagram name="tc">
)" + kHold + R"(
  <block type="Clock" name="t"/>
  <block type="Sine" name="trig" frequency="0.5"/>
  <block type="Integrator" name="i"/>
  <subsystem type="Hold" name="sh" trigger="trig.y" initial_output="-1"/>
  <connect from="t" to="sh.u"/>
  <connect from="trig.y" to="i"/>
  <log signal="sh.y" as="y"/>
  <simulation t_end="5" rtol="1e-9" output_interval="0.5"/>
</diagram>)";
  SimulationResult r = run_xml(xml);
  EXPECT_EQ(at(r, "y", 1.5), -1.0);
  EXPECT_NEAR(at(r, "y", 3.0), 2.0, 1e-9);
  EXPECT_NEAR(at(r, "y", 5.0), 4.0, 1e-9);
}

// Two proportional controllers of an integrating plant x' = u, r = 1, x(0) = 0: B
// (gain 2) until t = 1, A (gain 5) after, selected by complementary enables, each
// output 0 until it first runs and reset to 0 while disabled, so u = their sum. x(t) = 1 - e^(-2t) up to 1,
// then 1 - e^-2 e^(-5(t-1)); x is continuous at the switch and u jumps from
// 2 e^-2 to 5 e^-2 there.
TEST(EnabledSubsystem, ComplementaryEnablesSwitchControllersConsistently) {
  const std::string xml = R"(<diagram name="sw">
  <define name="Prop">
    <parameters><param name="K" value="1"/></parameters>
    <inport name="e"/>
    <block type="Gain" name="k" K="K"/>
    <connect from="e" to="k"/>
    <outport name="u" from="k"/>
  </define>
  <block type="Constant" name="r" value="1"/>
  <block type="Step" name="sel" time="1" initial="0" final="1"/>
  <block type="Bias" name="on_a" bias="-0.5"/>
  <block type="Gain" name="not_sel" K="-1"/>
  <block type="Bias" name="on_b" bias="0.5"/>
  <block type="Sum" name="err" signs="+-"/>
  <subsystem type="Prop" name="a" K="5" enable="on_a" outputs="reset"/>
  <subsystem type="Prop" name="b" K="2" enable="on_b" outputs="reset"/>
  <block type="Sum" name="u" signs="++"/>
  <block type="Integrator" name="x"/>
  <connect from="sel" to="on_a, not_sel"/>
  <connect from="not_sel" to="on_b"/>
  <connect from="r" to="err.in1"/>
  <connect from="x" to="err.in2"/>
  <connect from="err" to="a.e, b.e"/>
  <connect from="a.u" to="u.in1"/>
  <connect from="b.u" to="u.in2"/>
  <connect from="u" to="x"/>
  <log signal="x" as="x"/>
  <log signal="u" as="u"/>
  <simulation t_end="2" rtol="1e-10" atol="1e-12" output_interval="0.125"/>
</diagram>)";
  for (bool analytic : {false, true}) {
    SimulationResult r = run_xml(xml, analytic);
    for (double t : {0.5, 0.875})
      EXPECT_NEAR(at(r, "x", t), 1 - std::exp(-2 * t), 1e-7) << t;
    for (double t : {1.0, 1.25, 2.0})
      EXPECT_NEAR(at(r, "x", t), 1 - std::exp(-2.0) * std::exp(-5 * (t - 1)), 1e-7) << t;
    EXPECT_NEAR(at(r, "u", 1.0), 5 * std::exp(-2.0), 1e-7);  // right after the switch
    EXPECT_NEAR(at(r, "u", 0.875), 2 * (std::exp(-2 * 0.875)), 1e-7);
  }
}

// While the group sleeps its rows of the analytic Jacobian are zero, and so is every
// sensitivity through its held outputs; awake, they are the chain rule's.
//   group: x1' = -3 x1 + 1 (Integrator of 1 - 3 x1); outside: x2' = x1 (the outport)
TEST(EnabledSubsystem, AnalyticJacobianRowsOfASleepingGroupAreZero) {
  auto jacobian_for = [](double enable) {
    const std::string xml = R"(<diagram name="j">
  <define name="Lag">
    <block type="Constant" name="one" value="1"/>
    <block type="Gain" name="k" K="-3"/>
    <block type="Sum" name="s" signs="++"/>
    <block type="Integrator" name="x1"/>
    <connect from="one" to="s.in1"/>
    <connect from="k" to="s.in2"/>
    <connect from="s" to="x1"/>
    <connect from="x1" to="k"/>
    <outport name="y" from="x1"/>
  </define>
  <block type="Constant" name="en" value=")" + std::to_string(enable) + R"("/>
  <subsystem type="Lag" name="g" enable="en"/>
  <block type="Integrator" name="x2"/>
  <connect from="g.y" to="x2"/>
  <simulation t_end="1"/>
</diagram>)";
    LoadedDiagram loaded = load_diagram_text(xml, "t.xml");
    auto model = compile(std::move(loaded.diagram));
    Simulator sim(*model, loaded.simulation);
    sim.initialize();
    const std::vector<double> x = sim.state();
    AnalyticJacobian jac(*model, jacobian_sparsity(*model));
    std::vector<double> values(jac.pattern().rows.size());
    EXPECT_TRUE(jac.evaluate(0.0, x.data(), values.data()));
    // Dense, row-major over (g/x1.x, x2.x) in state order.
    std::vector<double> dense(4, 0.0);
    const SparsityPattern& p = jac.pattern();
    for (int j = 0; j < 2; ++j)
      for (int k = p.col_start[j]; k < p.col_start[j + 1]; ++k) dense[p.rows[k] * 2 + j] = values[k];
    return dense;
  };
  const std::vector<double> awake = jacobian_for(1.0), asleep = jacobian_for(-1.0);
  EXPECT_DOUBLE_EQ(awake[0], -3.0);  // dx1'/dx1
  EXPECT_DOUBLE_EQ(awake[2], 1.0);   // dx2'/dx1
  for (double v : asleep) EXPECT_EQ(v, 0.0);
}

// --- Refusals: FILE:LINE naming the subsystem ---

std::string error_of(const std::string& xml) {
  try {
    LoadedDiagram loaded = load_diagram_text(xml, "t.xml");
    auto model = compile(std::move(loaded.diagram));
    simulate(*model, loaded.simulation);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string with_instance(const std::string& instance, const std::string& define_body = "") {
  return R"(<diagram name="bad">
  <define name="Acc">
    <block type="Constant" name="one" value="1"/>
    <block type="Integrator" name="x"/>)" + define_body + R"(
    <connect from="one" to="x"/>
    <outport name="y" from="x"/>
  </define>
  <block type="Step" name="en"/>
  <block type="Constant" name="v3" value="1, 2, 3"/>
  )" + instance + R"(
</diagram>)";
}

void expect_error(const std::string& xml, int line, const std::string& part) {
  const std::string what = error_of(xml);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(what, m, std::regex("t\\.xml:(\\d+): error: (.*)"))) << "got: '" << what << "'";
  EXPECT_EQ(std::stoi(m[1]), line) << what;
  EXPECT_THAT(m[2].str(), HasSubstr(part));
}

TEST(ConditionalSubsystemErrors, BadAttributesNameTheSubsystemAndTheNearestValue) {
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="en" states="rest"/>)"), 10,
               "subsystem 'c': states 'rest' is not one of held, reset; did you mean 'reset'?");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="en" outputs="hold"/>)"), 10,
               "did you mean 'held'?");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" trigger="en" trigger_type="rise"/>)"), 10,
               "trigger_type 'rise' is not one of rising, falling, either; did you mean 'rising'?");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" states="reset"/>)"), 10,
               "subsystem 'c': states is an option of a conditional subsystem");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="en" trigger="en"/>)"), 10, "both enable and trigger");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" trigger="en" states="reset"/>)"), 10,
               "states is an option of an enabled subsystem");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="en" initial_output="1 +"/>)"), 10,
               "subsystem 'c': initial_output");
}

TEST(ConditionalSubsystemErrors, MissingOrWideSignalsAndTriggeredStatesAreRefused) {
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="enn"/>)"), 10,
               "subsystem 'c': enable=\"enn\": no block, subsystem or port named 'enn' in diagram 'bad'; did you mean 'en'?");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="v3"/>)"), 10,
               "enabled subsystem 'c': its enable signal 'v3.y' has width 3; an enable signal must be a scalar");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" trigger="en"/>)"), 10,
               "triggered subsystem 'c': 'c/x' (Integrator) has continuous states");
  expect_error(with_instance(R"(<subsystem type="Acc" name="c" enable="en"/>)", R"(
    <block type="Gain" name="enable"/>)"), 5, "duplicate name 'c/enable'");
  expect_error(with_instance(R"(<block type="EnablePort" name="p"/>)"), 10, "write <subsystem ... enable=\"SIGNAL\">");
}

TEST(ConditionalSubsystemErrors, ARunThatLocatesNoCrossingsIsRefused) {
  std::string xml = with_instance(R"(<subsystem type="Acc" name="c" enable="en"/>)");
  LoadedDiagram loaded = load_diagram_text(xml, "t.xml");
  auto model = compile(std::move(loaded.diagram));
  SimulationOptions o = loaded.simulation;
  o.zero_crossing = false;
  try {
    simulate(*model, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.xml:10: error: enabled subsystem 'c' switches at located zero crossings"));
    EXPECT_THAT(e.what(), HasSubstr("zero-crossing detection is off"));
  }
}

}  // namespace
}  // namespace blocksim
