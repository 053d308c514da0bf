// CVODE BDF's linear solvers (dense, band, KLU with the coloured Jacobian) give the
// same trajectories; `auto` picks by size; the option is read from the XML and
// checked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"
#include "tests/framework/mass_chain_fixture.h"
#include "tools/bench/scaling_diagram.h"

namespace blocksim {
namespace linear_solver_test {

using ::testing::HasSubstr;

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams";

SimulationResult run(CompiledModel& m, double t_end, const std::string& linear_solver, double rtol = 1e-6) {
  SimulationOptions o;
  o.t_end = t_end;
  o.solver.rtol = rtol;
  o.output_interval = 1e-2;
  o.solver.linear_solver = parse_choice<LinearSolverKind>(linear_solver);
  o.solver.jacobian = JacobianKind::Fd;  // the difference quotients each linear solver comes with
  SimulationResult r = simulate(m, o);
  EXPECT_FALSE(r.failure) << linear_solver << ": " << *r.failure;
  return r;
}

// Largest difference of a column between two runs, relative to `scale`.
double deviation(const SimulationResult& a, const SimulationResult& b, const std::string& column, double scale) {
  std::vector<double> x = a.column(column), y = b.column(column);
  EXPECT_EQ(x.size(), y.size());
  double worst = 0;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) worst = std::max(worst, std::abs(x[i] - y[i]) / scale);
  return worst;
}

// The spring-mass chain of mass_chain_fixture.h, long enough (2 x 40 states) for
// `auto` to take KLU; the first mass starts displaced.
Diagram chain(int k_masses) {
  Diagram d = testing::mass_chain(k_masses, [](int k) { return k == 0 ? 1.0 : 0.0; });
  d.log("x0", "first");
  d.log("x" + std::to_string(k_masses / 2), "middle");
  d.log("x" + std::to_string(k_masses - 1), "last");
  return d;
}

// All three solve the same Newton systems with the same difference-quotient
// Jacobian up to rounding; the rounding changes the Newton iterates and so, in this
// stick-slip system, eventually the steps. So each is compared with a reference
// solved at rtol 1e-10: each is as close to it as the dense solver is (within a
// factor 2, or 3e-4 of the scale). At rtol 1e-6 the dense solver's own global error
// reaches 1e-4 to 3e-4 of the scale in v and u here (1.5 s of saturation and
// stick-slip; where in that range depends on where the steps and root brackets
// fall), so the common bound is 1e-3 of the scale.
TEST(LinearSolver, DenseBandAndKluAgreeOnTheCascadeActuator) {
  auto m = compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml").diagram);
  const double t_end = 1.5;
  SimulationResult reference = run(*m, t_end, "dense", 1e-10);
  SimulationResult dense = run(*m, t_end, "dense");
  SimulationResult band = run(*m, t_end, "band");
  SimulationResult klu = run(*m, t_end, "klu");
  EXPECT_EQ(dense.linear_solver, "dense");
  EXPECT_EQ(band.linear_solver, "band");
  EXPECT_EQ(klu.linear_solver, "klu");
  const std::vector<std::pair<std::string, double>> columns{{"x", 0.1}, {"v", 0.5}, {"PA", 5e5}, {"PB", 5e5}, {"u", 10}};
  for (const auto& [column, scale] : columns) {
    const double dense_error = deviation(reference, dense, column, scale);
    for (const auto* r : {&dense, &band, &klu}) {
      const double error = deviation(reference, *r, column, scale);
      EXPECT_LT(error, std::max(2 * dense_error, 3e-4)) << r->linear_solver << " " << column;
      EXPECT_LT(error, 1e-3) << r->linear_solver << " " << column;
    }
  }
  for (const auto* r : {&band, &klu}) {
    // About the same work: the Jacobians agree.
    EXPECT_NEAR(static_cast<double>(r->stats.steps), static_cast<double>(dense.stats.steps), 0.1 * dense.stats.steps);
    EXPECT_GE(r->stats.jac_evals, 1);
  }
  // KLU's Jacobian takes one right-hand side per colour (5 for these 7 states),
  // and they are counted with the others.
  EXPECT_GT(klu.stats.rhs_evals, klu.stats.steps + 5 * klu.stats.jac_evals);
}

TEST(LinearSolver, DenseBandAndKluAgreeOnAChainAndAutoTakesKluThere) {
  auto m = compile(chain(40));
  ASSERT_EQ(m->num_states(), 80);
  SimulationResult dense = run(*m, 5, "dense");
  SimulationResult band = run(*m, 5, "band");
  SimulationResult klu = run(*m, 5, "klu");
  SimulationResult automatic = run(*m, 5, "auto");
  EXPECT_EQ(automatic.linear_solver, "klu");
  for (const auto* r : {&band, &klu, &automatic})
    for (const char* column : {"first", "middle", "last"})
      EXPECT_LT(deviation(dense, *r, column, 1.0), 2e-5) << r->linear_solver << " " << column;
  // Tridiagonal coupling of (v, x) pairs: 7 colours instead of 80 columns.
  EXPECT_LT(klu.stats.rhs_evals, dense.stats.rhs_evals);
}

// K integrators all coupled through one sum: x_i' = -0.1 sum_j x_j + i. Every
// derivative reads every state, so the pattern is full.
Diagram all_to_all(int k) {
  Diagram d("all_to_all");
  d.add("Sum", "total", {{"signs", std::string(static_cast<size_t>(k), '+')}});
  d.add("Gain", "gain", {{"K", "-0.1"}});
  d.connect("total", "gain");
  for (int i = 0; i < k; ++i) {
    std::string n = std::to_string(i);
    d.add("Constant", "c" + n, {{"value", n}});
    d.add("Sum", "in" + n, {{"signs", "++"}});
    d.add("Integrator", "x" + n);
    d.connect("gain", "in" + n + ".in1");
    d.connect("c" + n, "in" + n + ".in2");
    d.connect("in" + n, "x" + n);
    d.connect("x" + n, "total.in" + std::to_string(i + 1));
  }
  d.log("x0", "first");
  d.log("x" + std::to_string(k - 1), "last");
  return d;
}

TEST(LinearSolver, AutoKeepsDenseForAFullPatternAndKluStillSolvesIt) {
  auto m = compile(all_to_all(30));
  SimulationResult automatic = run(*m, 2, "auto");
  SimulationResult klu = run(*m, 2, "klu");
  EXPECT_EQ(automatic.linear_solver, "dense");
  EXPECT_EQ(klu.linear_solver, "klu");
  for (const char* column : {"first", "last"}) EXPECT_LT(deviation(automatic, klu, column, 10.0), 1e-5) << column;
}

TEST(LinearSolver, AutoTakesDenseForASmallModelAndAdamsHasNone) {
  auto m = compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml").diagram);
  EXPECT_EQ(run(*m, 0.05, "auto").linear_solver, "dense");
  SimulationOptions o;
  o.t_end = 0.05;
  o.solver.method = SolverMethod::CvodeAdams;
  o.solver.linear_solver = LinearSolverKind::Klu;  // ignored: fixed-point iteration
  EXPECT_EQ(simulate(*m, o).linear_solver, "");
}

TEST(LinearSolver, TwoActuatorCopiesOnKluFollowOneOnDense) {
  auto one = compile(load_diagram_text(bench::actuator_array_xml(1, 0.5), kDiagrams + "/a.xml").diagram);
  auto two = compile(load_diagram_text(bench::actuator_array_xml(2, 0.5), kDiagrams + "/a.xml").diagram);
  SimulationResult a = run(*one, 0.5, "dense"), b = run(*two, 0.5, "klu");
  EXPECT_LT(deviation(a, b, "x_first", 0.1), 1e-5);
  EXPECT_EQ(b.column("x_first"), b.column("x_last"));
}

const char* kLag = R"xml(<diagram name="lag">
  <block type="Step" name="u" time="0.5"/>
  <block type="TransferFunction" name="lag" num="1" den="0.5, 1"/>
  <connect from="u" to="lag"/>
  <log signal="lag" as="y"/>
  <simulation t_end="1" linear_solver="LS"/>
</diagram>
)xml";

std::string lag_with(const std::string& linear_solver) {
  std::string s = kLag;
  s.replace(s.find("LS"), 2, linear_solver);
  return s;
}

TEST(LinearSolver, ReadFromTheSimulationElement) {
  EXPECT_EQ(load_diagram_text(lag_with("klu"), "lag.xml").simulation.solver.linear_solver, LinearSolverKind::Klu);
  EXPECT_EQ(load_diagram_text(lag_with("band"), "lag.xml").simulation.solver.linear_solver, LinearSolverKind::Band);
  EXPECT_EQ(load_diagram_text(R"(<diagram name="d"><simulation t_end="1"/></diagram>)", "d.xml")
                .simulation.solver.linear_solver,
            LinearSolverKind::Auto);
  try {
    load_diagram_text(lag_with("sparse"), "lag.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lag.xml:6: error: <simulation> linear_solver: unknown linear solver 'sparse' "
                                    "(linear solvers: auto, dense, band, klu)"));
  }
}

}  // namespace
}  // namespace blocksim
