// DiagramTemplate (framework/studies/diagram_template.h): a run from the template is the run
// run_diagram gives for the same overrides, bit for bit, with the file read once;
// overrides reach subsystem instances; unknown names are errors; instances are
// independent of each other and of the threads they run on.
#include "framework/studies/diagram_template.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "framework/studies/batch.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace diagram_template_test {

using ::testing::HasSubstr;

const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";

RunOutcome reference(const std::string& file, const Overrides& overrides, const SimulationOverrides& sim = {}) {
  RunRequest r;
  r.diagram = file;
  r.load.overrides = overrides;
  r.simulation = sim;
  return run_diagram(r);
}

void expect_same(const RunOutcome& a, const RunOutcome& b) {
  EXPECT_EQ(a.result.columns, b.result.columns);
  ASSERT_EQ(a.result.values.size(), b.result.values.size());
  EXPECT_TRUE(a.result.values == b.result.values);  // bit for bit
  EXPECT_EQ(a.result.stats.steps, b.result.stats.steps);
  EXPECT_EQ(a.result.stats.rhs_evals, b.result.stats.rhs_evals);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].name, b.parameters[i].name);
    EXPECT_EQ(a.parameters[i].text, b.parameters[i].text);
    EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
  }
  EXPECT_EQ(a.options.t_end, b.options.t_end);
  EXPECT_EQ(a.units, b.units);
}

TEST(DiagramTemplate, RunsAreTheRunsOfRunDiagram) {
  SimulationOverrides sim;
  sim.t_end = 2.0;
  auto t = DiagramTemplate::load(kCascade);
  // Overrides reaching blocks directly, through subsystem parameters, and through
  // chains of expressions (plant/d sets the areas AA = pi*d^2/4, AB, the volumes...).
  for (const Overrides& o : {Overrides{}, Overrides{{"ML", "5"}, {"Kp", "150"}}, Overrides{{"plant/Cf", "0.7"}},
                             Overrides{{"plant/d", "0.016"}, {"x_final", "0.3"}}, Overrides{{"ctrl/position/N", "50"}},
                             Overrides{{"plant/ML", "4"}, {"Kp", "2*Kd + 100"}, {"Kd", "20"}}}) {
    RunOutcome a = t->run(o, sim);
    EXPECT_FALSE(a.result.failure);
    expect_same(a, reference(kCascade, o, sim));
  }
}

TEST(DiagramTemplate, BaseOverridesApplyBelowThePerRunOnes) {
  SimulationOverrides sim;
  sim.t_end = 1.0;
  LoadOptions base;
  base.overrides = {{"ML", "8"}, {"Kp", "100"}};
  auto t = DiagramTemplate::load(kCascade, base);
  EXPECT_EQ(t->parameter_value("ML"), 8);
  EXPECT_EQ(t->parameter_value("Kp", {{"Kp", "2*60"}}), 120);
  expect_same(t->run({{"Kp", "120"}}, sim), reference(kCascade, {{"ML", "8"}, {"Kp", "120"}}, sim));
}

TEST(DiagramTemplate, KnowsTheParametersOfEveryScope) {
  auto t = DiagramTemplate::load(kCascade);
  EXPECT_TRUE(t->has_parameter("Kp"));
  EXPECT_TRUE(t->has_parameter("plant/Cf"));
  EXPECT_TRUE(t->has_parameter("ctrl/position/N"));
  EXPECT_FALSE(t->has_parameter("Kq"));
  EXPECT_FALSE(t->has_parameter("nowhere/Kp"));
  EXPECT_EQ(t->parameter_value("plant/ML", {{"ML", "5"}}), 5);  // the instance takes ML from the diagram
  EXPECT_EQ(t->parameter_value("Kd"), 16.98);
  EXPECT_THAT(t->top_level_parameters(), ::testing::Contains("x_final"));
}

TEST(DiagramTemplate, UnknownNamesAndRejectedValuesAreInputErrors) {
  auto t = DiagramTemplate::load(kCascade);
  auto error_of = [&](const Overrides& o) -> std::string {
    try {
      t->instantiate(o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(error_of({{"Kq", "1"}}), HasSubstr("has no parameter 'Kq'"));
  EXPECT_THAT(error_of({{"nowhere/Kp", "1"}}), HasSubstr("no subsystem instance 'nowhere'"));
  EXPECT_THAT(error_of({{"Kp", "Kz"}}), HasSubstr("unknown name 'Kz'"));
  // A mass the piston rejects, named with its block.
  EXPECT_THAT(error_of({{"ML", "-3"}}), HasSubstr("plant/"));
}

TEST(DiagramTemplate, EveryInstanceIsIndependent) {
  auto t = DiagramTemplate::load(testing::first_order_loop());
  DiagramInstance a = t->instantiate({{"K", "1"}});
  DiagramInstance b = t->instantiate({{"K", "2"}});
  EXPECT_TRUE(a.reused);
  EXPECT_NE(a.model.get(), b.model.get());
  // One compiled layout for both; each its own blocks and workspace.
  EXPECT_EQ(a.model->layout().get(), b.model->layout().get());
  EXPECT_NE(&a.model->workspace(), &b.model->workspace());
  std::vector<double> xa(1), dxa(1), xb(1), dxb(1);
  xa[0] = xb[0] = 1.0;
  a.model->compute_derivatives(0, xa.data(), dxa.data());
  b.model->compute_derivatives(0, xb.data(), dxb.data());
  EXPECT_DOUBLE_EQ(dxa[0], -1.0);
  EXPECT_DOUBLE_EQ(dxb[0], -2.0);
}

TEST(DiagramTemplate, ParallelRunsGiveTheSerialResults) {
  auto t = DiagramTemplate::load(testing::first_order_loop());
  std::vector<RunOutcome> serial, parallel(8);
  for (int i = 0; i < 8; ++i) serial.push_back(t->run({{"K", std::to_string(0.5 + i)}}));
  parallel_for(8, 2, [&](size_t i) { parallel[i] = t->run({{"K", std::to_string(0.5 + static_cast<double>(i))}}); });
  for (size_t i = 0; i < 8; ++i) EXPECT_TRUE(serial[i].result.values == parallel[i].result.values) << i;
}

// A block text naming a parameter `e` depends on it: an override of e reaches the
// block (it is not taken for Euler's number and left out of the dependencies).
TEST(DiagramTemplate, AParameterNamedLikeAConstantIsADependency) {
  std::string file = testing::write_file("shadow.xml", R"xml(<?xml version="1.0"?>
<diagram name="shadow" version="1">
  <parameters><param name="e" value="0.5"/></parameters>
  <block type="Constant" name="c" value="2*e + pi"/>
  <log signal="c" as="y"/>
  <simulation t_end="1" output_interval="0.5"/>
</diagram>
)xml");
  auto t = DiagramTemplate::load(file);
  EXPECT_EQ(t->parameter_value("e"), 0.5);
  RunOutcome base = t->run({});
  EXPECT_DOUBLE_EQ(base.result.column("y").back(), 1.0 + M_PI);
  RunOutcome changed = t->run({{"e", "2"}});
  EXPECT_DOUBLE_EQ(changed.result.column("y").back(), 4.0 + M_PI);
  expect_same(changed, reference(file, {{"e", "2"}}));
}

// An Fcn expression naming parameters is evaluated again when an override reaches
// one of them, directly or through another parameter.
TEST(DiagramTemplate, AnOverrideReachesFcnExpressions) {
  std::string file = testing::write_file("fcn.xml", R"xml(<?xml version="1.0"?>
<diagram name="fcn" version="1">
  <parameters>
    <param name="K" value="2"/>
    <param name="x0" value="K/4"/>
    <param name="unused" value="1"/>
  </parameters>
  <block type="Constant" name="c" value="3"/>
  <block type="Fcn" name="f" expr="K*u^2 + x0"/>
  <connect from="c" to="f"/>
  <log signal="f" as="y"/>
  <simulation t_end="1" output_interval="0.5"/>
</diagram>
)xml");
  auto t = DiagramTemplate::load(file);
  EXPECT_DOUBLE_EQ(t->run({}).result.column("y").back(), 18.5);
  for (const Overrides& o : {Overrides{{"K", "4"}}, Overrides{{"x0", "-1"}}, Overrides{{"unused", "5"}}}) {
    RunOutcome a = t->run(o);
    expect_same(a, reference(file, o));
  }
  EXPECT_DOUBLE_EQ(t->run({{"K", "4"}}).result.column("y").back(), 37.0);
  EXPECT_DOUBLE_EQ(t->run({{"x0", "-1"}}).result.column("y").back(), 17.0);
}

TEST(DiagramTemplate, AParameterThatChangesAPortIsLoadedAfresh) {
  std::string file = testing::write_file("width.xml", R"xml(<?xml version="1.0"?>
<diagram name="width" version="1">
  <parameters><param name="w" value="1"/></parameters>
  <block type="Constant" name="c" value="1"/>
  <block type="Integrator" name="i" width="w"/>
  <connect from="c" to="i"/>
  <log signal="i" as="y"/>
  <simulation t_end="1" output_interval="0.5"/>
</diagram>
)xml");
  auto t = DiagramTemplate::load(file);
  EXPECT_TRUE(t->instantiate({{"w", "1"}}).reused);
  try {
    t->instantiate({{"w", "2"}});
    FAIL() << "a width-1 constant cannot feed a width-2 integrator";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("width"));
  }
}

TEST(DiagramTemplate, AParameterThatChangesASampleTimeIsCompiledAfresh) {
  std::string file = testing::write_file("rate.xml", R"xml(<?xml version="1.0"?>
<diagram name="rate" version="1">
  <parameters><param name="Ts" value="0.25"/></parameters>
  <block type="Clock" name="t"/>
  <block type="ZeroOrderHold" name="zoh" Ts="Ts"/>
  <connect from="t" to="zoh"/>
  <log signal="zoh" as="y"/>
  <simulation t_end="1" output_interval="0.1"/>
</diagram>
)xml");
  auto t = DiagramTemplate::load(file);
  DiagramInstance same = t->instantiate({{"Ts", "0.25"}});
  DiagramInstance other = t->instantiate({{"Ts", "0.5"}});
  EXPECT_TRUE(same.reused);
  EXPECT_FALSE(other.reused);
  EXPECT_NE(same.model->layout().get(), other.model->layout().get());
  // The hold's value at t = 0.7 is the clock at its last hit: 0.5 for both periods.
  EXPECT_DOUBLE_EQ(t->run({{"Ts", "0.25"}}).result.column("y")[7], 0.5);
  EXPECT_DOUBLE_EQ(t->run({{"Ts", "0.5"}}).result.column("y")[9], 0.5);
  EXPECT_DOUBLE_EQ(t->run({{"Ts", "0.25"}}).result.column("y")[9], 0.75);
  expect_same(t->run({{"Ts", "0.5"}}), reference(file, {{"Ts", "0.5"}}));
}

}  // namespace
}  // namespace blocksim
