// Algebraic loops solved with IDA: against closed forms, and against the same system
// written without the loop.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {
namespace algebraic_loop_test {

using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

SimulationOptions options(double t_end, double interval = 1e-2) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = interval;
  return o;
}

// y = u - a*y:  s = u - g,  g = a*s.  So s = u/(1 + a).
Diagram gain_loop(double a, const std::string& source = "Sine",
                  std::map<std::string, std::string> source_params = {{"amplitude", "1"}, {"frequency", "0.5"},
                                                                      {"bias", "0.3"}}) {
  Diagram d("gain_loop");
  d.add(source, "u", source_params);
  d.add("Sum", "s", {{"signs", "+-"}});
  d.add("Gain", "g", {{"K", std::to_string(a)}});
  d.connect(source == "Sine" ? "u.y" : "u", "s.in1");
  d.connect("g", "s.in2");
  d.connect("s", "g");
  d.log(source == "Sine" ? "u.y" : "u", "u");
  d.log("s", "y");
  return d;
}

TEST(AlgebraicLoopIda, GainLoopMatchesTheClosedForm) {
  const double a = 0.5;
  auto model = compile(gain_loop(a));
  ASSERT_EQ(model->algebraic_loops().size(), 1u);
  EXPECT_THAT(model->algebraic_loops()[0].ports, UnorderedElementsAre("s.y", "g.y"));
  ASSERT_EQ(model->algebraic_loops()[0].tearing.size(), 1u);
  EXPECT_EQ(model->num_algebraic(), 1);
  EXPECT_EQ(model->num_states(), 0);
  SimulationResult r = simulate(*model, options(4));
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.solver, "ida");
  EXPECT_GT(r.stats.steps, 0);
  std::vector<double> t = r.column("time"), u = r.column("u"), y = r.column("y");
  ASSERT_EQ(t.size(), 401u);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_DOUBLE_EQ(u[i], 0.3 + std::sin(M_PI * t[i])) << "t = " << t[i];
    EXPECT_NEAR(y[i], u[i] / (1 + a), 1e-10) << "t = " << t[i];
  }
}

TEST(AlgebraicLoopIda, StepIntoALoopIsExactOnBothSidesOfTheEdge) {
  // The row at the edge has u = 1, and the loop is solved there for it.
  const double a = 3;
  auto model = compile(gain_loop(a, "Step", {{"time", "0.1"}, {"final", "1"}}));
  SimulationResult r = simulate(*model, options(0.2, 1e-3));
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> t = r.column("time"), y = r.column("y");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(y[i], t[i] < 0.1 - 1e-12 ? 0.0 : 0.25, 1e-10) << "t = " << t[i];
  EXPECT_EQ(r.stats.restarts, 1);
}

TEST(AlgebraicLoopIda, ResidualIsTheTornSignalAsComputedMinusItsGuess) {
  // Whichever port is torn, r(z) = c - (1 + a) z: linear with slope -(1 + a).
  const double a = 0.5;
  auto model = compile(gain_loop(a));
  double r0 = 0, r1 = 0, z0 = 0.2, z1 = 1.2;
  ASSERT_TRUE(model->compute_residual(0.0, nullptr, &z0, nullptr, &r0));
  ASSERT_TRUE(model->compute_residual(0.0, nullptr, &z1, nullptr, &r1));
  EXPECT_NEAR((r1 - r0) / (z1 - z0), -(1 + a), 1e-12);
  // And zero at the solution (u(0) = 0.3).
  const std::string torn = model->algebraic_loops()[0].tearing[0];
  double z = torn == "s.y" ? 0.3 / (1 + a) : a * 0.3 / (1 + a), r = 1;
  ASSERT_TRUE(model->compute_residual(0.0, nullptr, &z, nullptr, &r));
  EXPECT_NEAR(r, 0.0, 1e-15);
}

TEST(AlgebraicLoopIda, VectorLoopHasOneUnknownPerElement) {
  const double a = 2;
  Diagram d("vector_loop");
  d.add("Constant", "u", {{"value", "1, -2, 3"}});
  d.add("Sum", "s", {{"signs", "+-"}});
  d.add("Gain", "g", {{"K", "2"}});
  d.connect("u", "s.in1");
  d.connect("g", "s.in2");
  d.connect("s", "g");
  d.log("s", "y");
  auto model = compile(std::move(d));
  EXPECT_EQ(model->num_algebraic(), 3);
  EXPECT_EQ(model->algebraic_loops()[0].unknowns, 3);
  SimulationResult r = simulate(*model, options(1, 0.1));
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> y1 = r.column("y[1]"), y2 = r.column("y[2]"), y3 = r.column("y[3]");
  for (size_t i = 0; i < y1.size(); ++i) {
    EXPECT_NEAR(y1[i], 1 / (1 + a), 1e-10);
    EXPECT_NEAR(y2[i], -2 / (1 + a), 1e-10);
    EXPECT_NEAR(y3[i], 3 / (1 + a), 1e-10);
  }
}

// y + y^3 = u, the real root by Cardano's formula.
double cubic_root(double u) {
  const double s = std::sqrt(u * u / 4 + 1.0 / 27);
  return std::cbrt(u / 2 + s) + std::cbrt(u / 2 - s);
}

TEST(AlgebraicLoopIda, NonlinearFcnLoopMatchesCardanoAndItsIntegral) {
  // f = u1 - u2^3 with u2 = f (a self-loop through the Fcn), u = 2 sin(2 pi t);
  // x integrates f, so x(t) = int_0^t y.
  Diagram d("cubic");
  d.add("Sine", "u", {{"amplitude", "2"}, {"frequency", "1"}});
  d.add("Fcn", "f", {{"expr", "u1 - u2^3"}, {"inputs", "2"}});
  d.add("Integrator", "x");
  d.connect("u.y", "f.in1");
  d.connect("f", "f.in2");
  d.connect("f", "x");
  d.log("u.y", "u");
  d.log("f", "y");
  d.log("x", "x");
  auto model = compile(std::move(d));
  EXPECT_THAT(model->algebraic_loops()[0].tearing, UnorderedElementsAre("f.y"));
  SimulationOptions o = options(2, 1e-3);
  o.solver.rtol = 1e-9;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> t = r.column("time"), u = r.column("u"), y = r.column("y"), x = r.column("x");
  // Simpson's rule on the closed form between output times: error O(dt^5), nil here.
  auto y_exact = [](double time) { return cubic_root(2 * std::sin(2 * M_PI * time)); };
  double integral = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(y[i], cubic_root(u[i]), 1e-12) << "t = " << t[i];
    if (i > 0)
      integral += (t[i] - t[i - 1]) / 6 *
                  (y_exact(t[i - 1]) + 4 * y_exact(0.5 * (t[i - 1] + t[i])) + y_exact(t[i]));
    EXPECT_NEAR(x[i], integral, 1e-7) << "t = " << t[i];
  }
  // The integral of an odd-symmetric period is zero.
  EXPECT_NEAR(x.back(), 0.0, 1e-6);
}

TEST(AlgebraicLoopIda, LoopInsideASubsystem) {
  // The subsystem is y = K (u - y), i.e. K/(1 + K) u; outside it, x' = y - x.
  // With u = 1 from t = 0.5: y = 0.8 and x = 0.8 (1 - exp(-(t - 0.5))).
  const std::string xml = R"(<diagram name="sub_loop">
  <define name="FeedbackGain">
    <parameters><param name="K" value="1"/></parameters>
    <inport name="u"/>
    <block type="Sum" name="e" signs="+-"/>
    <block type="Gain" name="k" K="K"/>
    <connect from="u" to="e.in1"/>
    <connect from="e" to="k"/>
    <connect from="k" to="e.in2"/>
    <outport name="y" from="k"/>
  </define>
  <block type="Step" name="r" time="0.5" final="1"/>
  <subsystem type="FeedbackGain" name="fb" K="4"/>
  <block type="Sum" name="d" signs="+-"/>
  <block type="Integrator" name="x"/>
  <connect from="r" to="fb.u"/>
  <connect from="fb.y" to="d.in1"/>
  <connect from="x" to="d.in2"/>
  <connect from="d" to="x"/>
  <log signal="fb.y" as="y"/>
  <log signal="x" as="x"/>
  <simulation t_end="3" rtol="1e-8" output_interval="0.01"/>
</diagram>)";
  LoadedDiagram loaded = load_diagram_text(xml, "sub_loop.xml");
  SimulationOptions o = loaded.simulation;
  auto model = compile(std::move(loaded.diagram));
  ASSERT_EQ(model->algebraic_loops().size(), 1u);
  EXPECT_THAT(model->algebraic_loops()[0].ports, UnorderedElementsAre("fb/e.y", "fb/k.y"));
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.solver, "ida");
  std::vector<double> t = r.column("time"), y = r.column("y"), x = r.column("x");
  for (size_t i = 0; i < t.size(); ++i) {
    const bool on = t[i] >= 0.5;
    EXPECT_NEAR(y[i], on ? 0.8 : 0.0, 1e-10) << "t = " << t[i];
    EXPECT_NEAR(x[i], on ? 0.8 * (1 - std::exp(-(t[i] - 0.5))) : 0.0, 1e-6) << "t = " << t[i];
  }
}

// A resistive node N between a source Vs (through R1), ground (R3), a slow capacitor
// C2 (through R2, tau 1 s) and a fast one C1 (through R4, tau 1e-5 s): a stiff
// index-1 DAE. With the loop, vN = R3 * (i1 - i2 - i4) where the currents depend on
// vN; without it, vN is Kirchhoff's law solved by hand:
//   vN = (Vs/R1 + v2/R2 + v1/R4) / (1/R1 + 1/R2 + 1/R3 + 1/R4).
constexpr double R1 = 1e3, R2 = 1e3, R3 = 1e3, R4 = 10, C1 = 1e-6, C2 = 1e-3;

void add_capacitors(Diagram& d) {
  d.add("Gain", "c1", {{"K", std::to_string(1 / C1)}});
  d.add("Integrator", "v1");
  d.add("Gain", "c2", {{"K", std::to_string(1 / C2)}});
  d.add("Integrator", "v2");
  d.connect("c1", "v1");
  d.connect("c2", "v2");
}

Diagram rc_with_loop() {
  Diagram d("rc_loop");
  d.add("Step", "vs", {{"time", "0.1"}, {"final", "1"}});
  d.add("Sum", "e1", {{"signs", "+-"}});
  d.add("Gain", "i1", {{"K", std::to_string(1 / R1)}});
  d.add("Sum", "e2", {{"signs", "+-"}});
  d.add("Gain", "i2", {{"K", std::to_string(1 / R2)}});
  d.add("Sum", "e4", {{"signs", "+-"}});
  d.add("Gain", "i4", {{"K", std::to_string(1 / R4)}});
  d.add("Sum", "i3", {{"signs", "+--"}});
  d.add("Gain", "vn", {{"K", std::to_string(R3)}});
  add_capacitors(d);
  d.connect("vs", "e1.in1");
  d.connect("vn", "e1.in2");
  d.connect("e1", "i1");
  d.connect("vn", "e2.in1");
  d.connect("v2", "e2.in2");
  d.connect("e2", "i2");
  d.connect("vn", "e4.in1");
  d.connect("v1", "e4.in2");
  d.connect("e4", "i4");
  d.connect("i1", "i3.in1");
  d.connect("i2", "i3.in2");
  d.connect("i4", "i3.in3");
  d.connect("i3", "vn");
  d.connect("i4", "c1");
  d.connect("i2", "c2");
  d.log("vn", "vn");
  d.log("v1", "v1");
  d.log("v2", "v2");
  return d;
}

Diagram rc_loop_free() {
  Diagram d("rc_ode");
  d.add("Step", "vs", {{"time", "0.1"}, {"final", "1"}});
  add_capacitors(d);
  const double g = 1 / R1 + 1 / R2 + 1 / R3 + 1 / R4;
  d.add("Fcn", "vn", {{"expr", "(u1/" + std::to_string(R1) + " + u2/" + std::to_string(R2) + " + u3/" +
                                   std::to_string(R4) + ")/" + std::to_string(g)},
                      {"inputs", "3"}});
  d.connect("vs", "vn.in1");
  d.connect("v2", "vn.in2");
  d.connect("v1", "vn.in3");
  d.add("Fcn", "i4", {{"expr", "(u1 - u2)/" + std::to_string(R4)}, {"inputs", "2"}});
  d.add("Fcn", "i2", {{"expr", "(u1 - u2)/" + std::to_string(R2)}, {"inputs", "2"}});
  d.connect("vn", "i4.in1");
  d.connect("v1", "i4.in2");
  d.connect("vn", "i2.in1");
  d.connect("v2", "i2.in2");
  d.connect("i4", "c1");
  d.connect("i2", "c2");
  d.log("vn", "vn");
  d.log("v1", "v1");
  d.log("v2", "v2");
  return d;
}

TEST(AlgebraicLoopIda, StiffRcNetworkMatchesTheLoopFreeSystem) {
  auto loop = compile(rc_with_loop());
  ASSERT_EQ(loop->algebraic_loops().size(), 1u);
  // vn and i3 are on every cycle; either alone breaks the loop.
  ASSERT_EQ(loop->algebraic_loops()[0].tearing.size(), 1u);
  EXPECT_THAT(loop->algebraic_loops()[0].tearing[0], ::testing::AnyOf("vn.y", "i3.y"));
  EXPECT_EQ(loop->num_states(), 2);
  SimulationOptions o = options(2, 1e-3);
  o.solver.rtol = 1e-8;
  SimulationResult a = simulate(*loop, o);
  ASSERT_FALSE(a.failure) << *a.failure;
  EXPECT_EQ(a.solver, "ida");
  // BDF copes with the 1e-5 s mode: an explicit method would need > 1e5 steps.
  EXPECT_LT(a.stats.steps, 5000);

  o.solver.method = SolverMethod::CvodeBdf;
  o.solver.rtol = 1e-10;
  SimulationResult b = simulate(*compile(rc_loop_free()), o);
  ASSERT_FALSE(b.failure) << *b.failure;
  ASSERT_EQ(a.rows(), b.rows());
  for (const char* c : {"vn", "v1", "v2"}) {
    std::vector<double> va = a.column(c), vb = b.column(c), t = a.column("time");
    for (size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(va[i], vb[i], 2e-6) << c << " at t = " << t[i];
  }
  // After 1.9 s the slow capacitor is well on its way: the comparison is not of zeros.
  EXPECT_GT(a.column("v2").back(), 0.2);
}

TEST(AlgebraicLoopIda, IdaOnALoopFreeDiagramMatchesTheClosedForm) {
  // x' = u - x, u = 1 from 0.5 s: x = 1 - exp(-(t - 0.5)).
  Diagram d("lag");
  d.add("Step", "u", {{"time", "0.5"}, {"final", "1"}});
  d.add("Sum", "e", {{"signs", "+-"}});
  d.add("Integrator", "x");
  d.connect("u", "e.in1");
  d.connect("x", "e.in2");
  d.connect("e", "x");
  d.log("x", "x");
  auto model = compile(std::move(d));
  EXPECT_TRUE(model->algebraic_loops().empty());
  SimulationOptions o = options(3);
  o.solver.method = SolverMethod::Ida;
  o.solver.rtol = 1e-8;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.solver, "ida");
  EXPECT_EQ(r.linear_solver, "dense");
  std::vector<double> t = r.column("time"), x = r.column("x");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], t[i] < 0.5 ? 0.0 : 1 - std::exp(-(t[i] - 0.5)), 1e-6) << "t = " << t[i];
  EXPECT_EQ(r.stats.restarts, 1);
}

TEST(AlgebraicLoopIda, OtherSolversRefuseALoopNamingIt) {
  for (const char* method : {"cvode-bdf", "cvode-adams", "rk4"}) {
    auto model = compile(gain_loop(0.5));
    SimulationOptions o = options(1);
    o.solver.method = parse_choice<SolverMethod>(method);
    EXPECT_THAT([&] { simulate(*model, o); },
                ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                    HasSubstr("algebraic loop through "), HasSubstr("s.y"), HasSubstr("g.y"),
                    HasSubstr("solver '" + std::string(method) + "' cannot solve algebraic loops; use ida"))));
  }
}

TEST(AlgebraicLoopIda, InitializeHooksSeeTheSolvedLoop) {
  // A RateLimiter starts at its input's value: here the loop's solution 0.3/1.5.
  Diagram d = gain_loop(0.5);
  d.add("RateLimiter", "rl", {{"rising", "1"}, {"falling", "-1"}, {"tau", "0.01"}});
  d.connect("s", "rl");
  d.log("rl", "rl");
  auto model = compile(std::move(d));
  std::vector<double> x0 = model->initial_states(0.0);
  ASSERT_EQ(x0.size(), 1u);
  EXPECT_NEAR(x0[0], 0.2, 1e-12);
}

SimulationResult run_self_loop(const std::string& type, std::map<std::string, std::string> params) {
  Diagram d("bad_loop");
  d.add("Constant", "c", {{"value", "1"}});
  d.add(type, "s", std::move(params));
  d.add("Integrator", "x");
  d.connect("c", "s.in1");
  d.connect("s", "s.in2");
  d.connect("s", "x");
  d.log("s", "y");
  auto model = compile(std::move(d));
  return simulate(*model, options(1));
}

TEST(AlgebraicLoopIda, SingularLoopFailsNamingItsPortsAndTheTime) {
  // y = 1 + y: the loop's Jacobian is singular, and there is no solution.
  SimulationResult r = run_self_loop("Sum", {{"signs", "++"}});
  ASSERT_TRUE(r.failure);
  EXPECT_DOUBLE_EQ(r.failure_time, 0.0);
  EXPECT_THAT(*r.failure, HasSubstr("failed at t = 0"));
  EXPECT_THAT(*r.failure, HasSubstr("algebraic loop through s.y (tearing s.y)"));
}

TEST(AlgebraicLoopIda, LoopWithoutARealSolutionFails) {
  // y = 1 + y^2 has no real root: Newton cannot converge.
  SimulationResult r = run_self_loop("Fcn", {{"expr", "u1 + u2^2"}, {"inputs", "2"}});
  ASSERT_TRUE(r.failure);
  EXPECT_DOUBLE_EQ(r.failure_time, 0.0);
  EXPECT_THAT(*r.failure, HasSubstr("IDACalcIC failed at t = 0"));
  EXPECT_THAT(*r.failure, HasSubstr("algebraic loop through s.y"));
}

TEST(AlgebraicLoopIda, LoopTurningSingularMidRunFailsThere) {
  // y = 1 - p y with p = -t: y = 1/(1 - t), and the loop is singular at t = 1.
  Diagram d("blow_up");
  d.add("Constant", "u", {{"value", "1"}});
  d.add("Ramp", "p", {{"slope", "-1"}});
  d.add("Sum", "s", {{"signs", "+-"}});
  d.add("Product", "m", {{"ops", "**"}});
  d.connect("u", "s.in1");
  d.connect("m", "s.in2");
  d.connect("p", "m.in1");
  d.connect("s", "m.in2");
  d.log("s", "y");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(2));
  ASSERT_TRUE(r.failure);
  EXPECT_GT(r.failure_time, 0.9);
  EXPECT_LT(r.failure_time, 1.0 + 1e-6);
  EXPECT_THAT(*r.failure, HasSubstr("algebraic loop through "));
  EXPECT_THAT(*r.failure, HasSubstr("s.y"));
  EXPECT_THAT(*r.failure, HasSubstr("m.y"));
  // The rows up to the failure are there, and right.
  std::vector<double> t = r.column("time"), y = r.column("y");
  ASSERT_GT(t.size(), 50u);
  for (size_t i = 0; i < t.size() && t[i] < 0.9; ++i) EXPECT_NEAR(y[i], 1 / (1 - t[i]), 1e-8 / (1 - t[i]));
}

// y = u - a*y with u = 3 sin(2 pi t), a = 0.5, so y = 2 sin(2 pi t), into a Saturation
// [-1, 1]: IDA locates its crossings, whose surfaces depend on the loop unknown, at
// sin = +-1/2: t = 1/12, 5/12, 7/12, 11/12. `loop` false: the same without the loop
// (u = 2 sin), on IDA as well.
void expect_saturation_events_on_ida(bool loop) {
  Diagram d("loop_into_saturation");
  d.add("Sine", "u", {{"amplitude", loop ? "3" : "2"}, {"frequency", "1"}});
  d.add("Saturation", "sat", {{"lower", "-1"}, {"upper", "1"}});
  d.add("Integrator", "area");
  if (loop) {
    d.add("Sum", "s", {{"signs", "+-"}});
    d.add("Gain", "g", {{"K", "0.5"}});
    d.connect("u.y", "s.in1");
    d.connect("g", "s.in2");
    d.connect("s", "g");
    d.connect("s", "sat.u");
  } else {
    d.connect("u.y", "sat.u");
  }
  d.connect("sat", "area.u");
  d.log("sat", "y");
  d.log("area", "area");
  auto model = compile(std::move(d));
  EXPECT_EQ(model->num_algebraic(), loop ? 1 : 0);
  SimulationOptions o = options(1, 1e-3);
  o.solver.method = loop ? SolverMethod::Auto : SolverMethod::Ida;
  o.solver.rtol = 1e-8;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.solver, "ida");
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  std::vector<ZeroCrossingEvent> ev;
  for (const auto& e : r.events)
    if (e.block == "sat") ev.push_back(e);
  ASSERT_EQ(ev.size(), 4u);
  const double expected[] = {1.0 / 12, 5.0 / 12, 7.0 / 12, 11.0 / 12};
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(ev[k].time, expected[k], 1e-9) << k;
  // Half a period of the clipped sine: 2 (1 - cos(pi/6))/pi + 1/3; a whole one: 0.
  const double half = 2 * (1 - std::cos(M_PI / 6)) / M_PI + 1.0 / 3;
  std::vector<double> area = r.column("area");
  EXPECT_NEAR(area[500], half, 1e-6);
  EXPECT_NEAR(area.back(), 0.0, 1e-6);
}

TEST(AlgebraicLoopIda, LocatesZeroCrossingsThatDependOnTheLoop) { expect_saturation_events_on_ida(true); }
TEST(AlgebraicLoopIda, LocatesZeroCrossingsWithoutALoopToo) { expect_saturation_events_on_ida(false); }

TEST(AlgebraicLoopIda, TwoLoopsAreTornSeparately) {
  Diagram d("two");
  for (const char* p : {"a", "b"}) {
    std::string s = std::string(p) + "s", g = std::string(p) + "g";
    d.add("Constant", std::string(p) + "c", {{"value", "3"}});
    d.add("Sum", s, {{"signs", "+-"}});
    d.add("Gain", g, {{"K", p == std::string("a") ? "2" : "5"}});
    d.connect(std::string(p) + "c", s + ".in1");
    d.connect(s, g);
    d.connect(g, s + ".in2");
    d.log(s, s);
  }
  auto model = compile(std::move(d));
  EXPECT_EQ(model->algebraic_loops().size(), 2u);
  EXPECT_EQ(model->num_algebraic(), 2);
  SimulationResult r = simulate(*model, options(1, 0.25));
  ASSERT_FALSE(r.failure) << *r.failure;
  for (double v : r.column("as")) EXPECT_NEAR(v, 1.0, 1e-10);
  for (double v : r.column("bs")) EXPECT_NEAR(v, 0.5, 1e-10);
}

}  // namespace
}  // namespace blocksim
