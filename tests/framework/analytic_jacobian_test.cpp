// The analytic Jacobian (framework/jacobian/analytic_jacobian.h): exact on a linear diagram,
// equal to an independent central difference of the whole right-hand side on the
// nonlinear actuator, fewer right-hand sides for the same trajectory in simulation,
// and `auto`'s fallback to finite differences when a block that matters has no
// partials.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/jacobian/analytic_jacobian.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/jacobian/jacobian_sparsity.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {
namespace analytic_jacobian_test {

using ::testing::HasSubstr;

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams";

// J at (t, x) as a dense row-major n x n matrix.
std::vector<double> analytic_dense(CompiledModel& m, double t, const std::vector<double>& x) {
  AnalyticJacobian jac(m, jacobian_sparsity(m));
  std::vector<double> values(static_cast<size_t>(jac.pattern().nonzeros()));
  EXPECT_TRUE(jac.evaluate(t, x.data(), values.data()));
  const int n = m.num_states();
  std::vector<double> dense(static_cast<size_t>(n) * n, 0.0);
  const SparsityPattern& p = jac.pattern();
  for (int j = 0; j < n; ++j)
    for (int k = p.col_start[j]; k < p.col_start[j + 1]; ++k) dense[static_cast<size_t>(p.rows[k]) * n + j] = values[k];
  return dense;
}

// A mass-spring-damper (v' = -4 x - 0.5 v + F, x' = v) driving a second-order
// filter 1/(s^2 + 3 s + 2): Integrators, Gains, a Sum, a Step and a
// TransferFunction, whose A matrix is known.
Diagram linear_diagram() {
  Diagram d("linear");
  d.add("Step", "force", {{"time", "0"}, {"final", "1"}});
  d.add("Integrator", "vel", {{"x0", "0.3"}});
  d.add("Integrator", "pos", {{"x0", "-0.2"}});
  d.add("Gain", "spring", {{"K", "-4"}});
  d.add("Gain", "damper", {{"K", "-0.5"}});
  d.add("Sum", "acc", {{"signs", "+++"}});
  d.add("TransferFunction", "filter", {{"num", "1"}, {"den", "1, 3, 2"}});
  d.connect("pos", "spring");
  d.connect("vel", "damper");
  d.connect("spring", "acc.in1");
  d.connect("damper", "acc.in2");
  d.connect("force", "acc.in3");
  d.connect("acc", "vel");
  d.connect("vel", "pos");
  d.connect("pos", "filter");
  d.log("filter", "y");
  return d;
}

TEST(AnalyticJacobian, EqualsTheAMatrixOfALinearDiagramExactly) {
  auto m = compile(linear_diagram());
  ASSERT_EQ(AnalyticJacobian::unavailable_reason(*m), "");
  ASSERT_EQ(m->num_states(), 4);  // vel, pos, filter.x[1], filter.x[2]: diagram order
  const std::vector<double> x{0.3, -0.2, 0.7, -1.1};
  const std::vector<double> expected{
      -0.5, -4, 0, 0,   // vel' = -4 pos - 0.5 vel + F
      1, 0, 0, 0,       // pos' = vel
      0, 0, 0, 1,       // filter: x1' = x2
      0, 1, -2, -3,     //         x2' = pos - 2 x1 - 3 x2
  };
  EXPECT_EQ(analytic_dense(*m, 0.5, x), expected);
}

// Central differences of the whole right-hand side, column by column: independent
// of the blocks' partials and of the chain rule.
std::vector<double> central_difference(CompiledModel& m, double t, std::vector<double> x) {
  const int n = m.num_states();
  std::vector<double> dense(static_cast<size_t>(n) * n), fp(n), fm(n);
  for (int j = 0; j < n; ++j) {
    const double saved = x[j];
    const double h = 1e-7 * std::max(std::abs(saved), m.state_nominals()[j]);
    x[j] = saved + h;
    EXPECT_TRUE(m.compute_derivatives(t, x.data(), fp.data()));
    x[j] = saved - h;
    EXPECT_TRUE(m.compute_derivatives(t, x.data(), fm.data()));
    x[j] = saved;
    for (int i = 0; i < n; ++i) dense[static_cast<size_t>(i) * n + j] = (fp[i] - fm[i]) / (2 * h);
  }
  return dense;
}

// The cascade closed loop: PID, P, Sums and Saturation around the pneumatic
// actuator (orifices, valve, chambers evaluated twice in the order, piston, LuGre).
// At a point in mid-stroke, moving, with both chambers pressurised and the
// controller unsaturated, every entry agrees with the central difference.
TEST(AnalyticJacobian, MatchesACentralDifferenceOnTheCascadeActuator) {
  auto m = compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml").diagram);
  ASSERT_EQ(AnalyticJacobian::unavailable_reason(*m), "");
  std::vector<double> x = m->initial_states(0);
  const auto& names = m->state_names();
  auto set = [&](const std::string& suffix, double value) {
    auto it = std::find_if(names.begin(), names.end(), [&](const std::string& s) {
      return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    });
    ASSERT_NE(it, names.end()) << suffix;
    x[static_cast<size_t>(it - names.begin())] = value;
  };
  set("piston.x", 0.33);
  set("piston.v", 0.04);
  set("chamberA.P", 3.1e5);
  set("chamberB.P", 2.2e5);
  set("friction.z", 2e-5);
  set("pid.I", 0.05);
  const int n = m->num_states();
  const double t = 0.5;
  const std::vector<double> analytic = analytic_dense(*m, t, x);
  const std::vector<double> fd = central_difference(*m, t, x);
  int nonzeros = 0;
  for (int i = 0; i < n; ++i) {
    double row_max = 0;
    for (int j = 0; j < n; ++j) row_max = std::max(row_max, std::abs(fd[static_cast<size_t>(i) * n + j]));
    for (int j = 0; j < n; ++j) {
      const double a = analytic[static_cast<size_t>(i) * n + j], f = fd[static_cast<size_t>(i) * n + j];
      nonzeros += a != 0;
      EXPECT_NEAR(a, f, 1e-5 * std::abs(f) + 1e-7 * row_max) << names[i] << " / " << names[j];
    }
  }
  EXPECT_GT(nonzeros, 2 * n);  // not a trivially empty Jacobian
}

SimulationResult run(CompiledModel& m, const std::string& jacobian, const std::string& linear_solver) {
  SimulationOptions o;
  o.t_end = 1.5;
  o.output_interval = 1e-2;
  o.solver.jacobian = parse_choice<JacobianKind>(jacobian);
  o.solver.linear_solver = parse_choice<LinearSolverKind>(linear_solver);
  SimulationResult r = simulate(m, o);
  EXPECT_FALSE(r.failure) << jacobian << ": " << *r.failure;
  return r;
}

double deviation(const SimulationResult& a, const SimulationResult& b, const std::string& column) {
  std::vector<double> x = a.column(column), y = b.column(column);
  EXPECT_EQ(x.size(), y.size());
  double worst = 0;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
  return worst;
}

// Same trajectory (the Jacobian changes only the Newton iterates, so the runs agree
// to the integration tolerance), fewer right-hand sides: the dense FD Jacobian costs
// 7 per evaluation, the coloured one 6, the analytic one none.
TEST(AnalyticJacobian, SimulatesTheSameTrajectoryWithFewerRightHandSides) {
  auto m = compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml").diagram);
  for (const char* ls : {"dense", "band", "klu"}) {
    SimulationResult fd = run(*m, "fd", ls);
    SimulationResult analytic = run(*m, "analytic", ls);
    EXPECT_EQ(fd.jacobian, "fd");
    EXPECT_EQ(analytic.jacobian, "analytic");
    EXPECT_EQ(analytic.linear_solver, ls);
    EXPECT_LT(deviation(fd, analytic, "x"), 2e-4) << ls;  // m, of a 0.1 m step
    EXPECT_LT(deviation(fd, analytic, "v"), 2e-3) << ls;  // m/s
    EXPECT_GT(analytic.stats.jac_evals, 10) << ls;
    EXPECT_LT(analytic.stats.rhs_evals, fd.stats.rhs_evals - 5 * analytic.stats.jac_evals) << ls;
    EXPECT_GT(analytic.stats.jac_seconds, 0.0) << ls;
  }
  EXPECT_EQ(run(*m, "auto", "dense").jacobian, "analytic");
}

// The linear diagram with the spring through an Fcn, which has no partials.
Diagram with_fcn_in_the_loop() {
  Diagram e("fcn");
  e.add("Step", "force", {{"time", "0"}, {"final", "1"}});
  e.add("Integrator", "vel", {{"x0", "0"}});
  e.add("Integrator", "pos", {{"x0", "0"}});
  e.add("Fcn", "spring", {{"expr", "-4*u"}});
  e.add("Sum", "acc", {{"signs", "++"}});
  e.connect("pos", "spring");
  e.connect("spring", "acc.in1");
  e.connect("force", "acc.in2");
  e.connect("acc", "vel");
  e.connect("vel", "pos");
  e.log("pos", "x");
  return e;
}

TEST(AnalyticJacobian, AutoFallsBackToFiniteDifferencesWhenABlockHasNoPartials) {
  auto m = compile(with_fcn_in_the_loop());
  EXPECT_EQ(AnalyticJacobian::unavailable_reason(*m), "block 'spring' (Fcn) provides no partial derivatives");
  SimulationOptions o;
  o.t_end = 1;
  SimulationResult automatic = simulate(*m, o);
  EXPECT_EQ(automatic.jacobian, "fd");
  o.solver.jacobian = JacobianKind::Analytic;
  try {
    simulate(*m, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("jacobian 'analytic' is not available: block 'spring' (Fcn) provides no partial "
                                    "derivatives (use 'auto' or 'fd')"));
  }
  // The fallback solves it: x'' = -4 x + 1 from rest, x = (1 - cos 2t)/4.
  EXPECT_NEAR(automatic.column("x").back(), (1 - std::cos(2.0)) / 4, 1e-5);
}

// A block that matters only to a log needs no partials.
TEST(AnalyticJacobian, BlocksThatFeedOnlyLogsNeedNoPartials) {
  Diagram d = linear_diagram();
  d.add("Fcn", "energy", {{"expr", "u^2"}});
  d.connect("pos", "energy");
  d.log("energy", "e");
  auto m = compile(std::move(d));
  EXPECT_EQ(AnalyticJacobian::unavailable_reason(*m), "");
  SimulationOptions o;
  o.t_end = 0.5;
  EXPECT_EQ(simulate(*m, o).jacobian, "analytic");
}

// Algebraic loops run on IDA with its own difference quotients: `auto` says fd,
// `analytic` is refused with the reason.
TEST(AnalyticJacobian, AlgebraicLoopsKeepFiniteDifferences) {
  Diagram d("loop");
  d.add("Step", "r", {{"time", "0"}, {"final", "1"}});
  d.add("Sum", "s", {{"signs", "+-"}});
  d.add("Gain", "g", {{"K", "2"}});
  d.add("Integrator", "i", {});
  d.connect("r", "s.in1");
  d.connect("g", "s.in2");
  d.connect("s", "g");
  d.connect("s", "i");
  d.log("i", "y");
  auto m = compile(std::move(d));
  ASSERT_GT(m->num_algebraic(), 0);
  EXPECT_THAT(AnalyticJacobian::unavailable_reason(*m), HasSubstr("algebraic loops"));
  SimulationOptions o;
  o.t_end = 0.2;
  EXPECT_EQ(simulate(*m, o).jacobian, "fd");
  o.solver.jacobian = JacobianKind::Analytic;
  EXPECT_THROW(simulate(*m, o), InputError);
}

const char* kLagXml = R"(<diagram name="lag" version="1">
  <block type="Step" name="u" final="1"/>
  <block type="TransferFunction" name="lag" num="1" den="0.1, 1"/>
  <connect from="u" to="lag"/>
  <log signal="lag" as="y"/>
  <simulation t_end="1" jacobian="KIND"/>
</diagram>
)";

std::string lag_with(const std::string& kind) {
  std::string s = kLagXml;
  s.replace(s.find("KIND"), 4, kind);
  return s;
}

TEST(AnalyticJacobian, ReadFromTheSimulationElement) {
  EXPECT_EQ(load_diagram_text(lag_with("fd"), "lag.xml").simulation.solver.jacobian, JacobianKind::Fd);
  EXPECT_EQ(load_diagram_text(lag_with("analytic"), "lag.xml").simulation.solver.jacobian, JacobianKind::Analytic);
  try {
    load_diagram_text(lag_with("symbolic"), "lag.xml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lag.xml:6: error: <simulation> jacobian: unknown Jacobian 'symbolic' "
                                    "(Jacobians: auto, analytic, fd)"));
  }
}

}  // namespace
}  // namespace blocksim
