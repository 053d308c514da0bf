// The Jacobian pattern from the compiled graph against brute-force numerical
// Jacobians, the column colouring, and the coloured finite differences against
// one-column-at-a-time ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/jacobian/jacobian_sparsity.h"
#include "framework/loader/xml_loader.h"
#include "tests/framework/mass_chain_fixture.h"
#include "tools/bench/scaling_diagram.h"

namespace blocksim {
namespace jacobian_sparsity_test {

using Entries = std::set<std::pair<int, int>>;  // (row, column)

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams";

Entries pattern_entries(const SparsityPattern& p) {
  Entries e;
  for (int j = 0; j < p.n; ++j)
    for (int k = p.col_start[j]; k < p.col_start[j + 1]; ++k) e.insert({p.rows[k], j});
  return e;
}

// Every (i, j) where perturbing state j changes derivative i at x. A derivative that
// does not read a state is computed bit for bit the same, so the test is exact
// equality; a real dependence shows with a large enough step (1e-4 of the state's
// magnitude) unless it vanishes at this point (a saturated output), which is why the
// callers take the union over several random points.
Entries numerical_nonzeros(CompiledModel& m, const std::vector<double>& x, double t) {
  const int n = m.num_states();
  std::vector<double> f0(n), f(n), xp = x;
  EXPECT_TRUE(m.compute_derivatives(t, x.data(), f0.data()));
  Entries e;
  for (int j = 0; j < n; ++j) {
    xp[j] = x[j] + 1e-4 * std::max(std::abs(x[j]), m.state_nominals()[j]);
    EXPECT_TRUE(m.compute_derivatives(t, xp.data(), f.data()));
    xp[j] = x[j];
    for (int i = 0; i < n; ++i)
      if (f[i] != f0[i]) e.insert({i, j});
  }
  return e;
}

// Random states around `centre`, each within `spread` of its nominal magnitude.
std::vector<double> random_point(const CompiledModel& m, const std::vector<double>& centre, double spread,
                                 std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x = centre;
  for (int j = 0; j < m.num_states(); ++j) x[j] += spread * m.state_nominals()[j] * u(rng);
  return x;
}

std::string names(const CompiledModel& m, const Entries& e) {
  std::string s;
  for (auto [i, j] : e) s += "  d " + m.state_names()[i] + " / d " + m.state_names()[j] + "\n";
  return s;
}

// The spring-mass chain of mass_chain_fixture.h, masses at 0.1, 0.2, ...
Diagram mass_chain(int k_masses) {
  Diagram d = testing::mass_chain(k_masses, [](int k) { return 0.1 * (k + 1); });
  d.log("x0", "x0");
  return d;
}

std::unique_ptr<CompiledModel> cascade_model() {
  return compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml").diagram);
}

TEST(JacobianSparsity, ChainPatternIsExactlyTheNumericalNonzeros) {
  auto m = compile(mass_chain(5));
  SparsityPattern p = jacobian_sparsity(*m);
  ASSERT_EQ(p.n, 10);
  std::mt19937 rng(1);
  Entries numerical;
  for (int trial = 0; trial < 3; ++trial) {
    Entries e = numerical_nonzeros(*m, random_point(*m, m->initial_states(0), 0.5, rng), 0.0);
    numerical.insert(e.begin(), e.end());
  }
  // The pattern always holds the diagonal (SUNDIALS forms I - gamma J in place), so
  // add it here; x(k)' = v(k) has none of its own.
  for (int i = 0; i < p.n; ++i) numerical.insert({i, i});
  EXPECT_EQ(pattern_entries(p), numerical) << "pattern minus numerical:\n"
                                           << names(*m, [&] {
                                                Entries d;
                                                for (auto e : pattern_entries(p))
                                                  if (!numerical.count(e)) d.insert(e);
                                                return d;
                                              }());
  // In the (v0, x0, v1, x1, ...) layout, v(k)' reads x(k-1) one column left and
  // x(k+1) three columns right; x(k)' = v(k) one column left.
  EXPECT_EQ(p.upper_bandwidth(), 3);
  EXPECT_EQ(p.lower_bandwidth(), 1);
}

TEST(JacobianSparsity, CascadePatternCoversTheNumericalNonzerosWithJustifiedExtras) {
  // Starting 1 mm short of the set point, so that neither the PID nor the valve
  // voltage saturates, and the valve is open (a saturated output or a closed valve
  // hides the controller's dependences, also when a block holds its saturation or
  // its flow direction as a mode between events).
  LoadOptions near_set_point;
  near_set_point.overrides = {{"plant/x0", "0.349"}};
  auto m = compile(load_diagram(kDiagrams + "/closed_loop_cascade.xml", near_set_point).diagram);
  SparsityPattern p = jacobian_sparsity(*m);
  ASSERT_EQ(p.n, 7);
  const auto& s = m->state_names();
  auto index = [&](const std::string& name) {
    return static_cast<int>(std::find(s.begin(), s.end(), name) - s.begin());
  };
  // Around there: moving slowly, chamber pressures between supply and ambient, the
  // PID's filter state at Kd e = 0; each state within 1 % of its nominal magnitude.
  std::vector<double> centre = m->initial_states(0);
  centre[index("plant/chamberA.P")] = 3e5;
  centre[index("plant/chamberB.P")] = 3e5;
  std::mt19937 rng(7);
  Entries numerical;
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<double> x = random_point(*m, centre, 0.01, rng);
    Entries e = numerical_nonzeros(*m, x, 0.5);
    numerical.insert(e.begin(), e.end());
  }
  for (int i = 0; i < p.n; ++i) numerical.insert({i, i});
  Entries pattern = pattern_entries(p);
  Entries missing;  // numerically nonzero but not in the pattern: never allowed
  for (auto e : numerical)
    if (!pattern.count(e)) missing.insert(e);
  EXPECT_TRUE(missing.empty()) << "the pattern misses:\n" << names(*m, missing);

  // The pattern is block-level (see jacobian_sparsity.h). Its extras here are
  // exactly the pairs where a block's hook ignores something it could read:
  auto pair = [&](const char* row, const char* col) { return std::pair{index(row), index(col)}; };
  const Entries justified{
      // A block's derivatives may read all its states:
      pair("ctrl/position/pid.F", "ctrl/position/pid.I"),  // dF/dt = N (Kd e - F)
      pair("ctrl/position/pid.I", "ctrl/position/pid.F"),  // F enters dI/dt only while saturated
      pair("plant/piston.v", "plant/piston.x"),            // x enters dv/dt only at the end stops
      // ... and all its inputs: dx/dt = v reads none of the piston's inputs.
      pair("plant/piston.x", "plant/chamberA.P"),
      pair("plant/piston.x", "plant/chamberB.P"),
      pair("plant/piston.x", "plant/friction.z"),
      // A block's outputs may read all its states: the piston's x output does not
      // read v (so the PID, fed e = ref - x, gets v's column), nor does its v output
      // read x (so the friction, fed v, gets x's column).
      pair("ctrl/position/pid.I", "plant/piston.v"),
      pair("ctrl/position/pid.F", "plant/piston.v"),
      pair("plant/friction.z", "plant/piston.x"),
  };
  Entries extras;
  for (auto e : pattern)
    if (!numerical.count(e)) extras.insert(e);
  EXPECT_EQ(extras, justified) << "extras:\n" << names(*m, extras);
  EXPECT_EQ(p.nonzeros(), static_cast<int>(numerical.size() + justified.size()));
}

void expect_valid_colouring(const SparsityPattern& p, const ColumnColouring& c) {
  std::vector<int> row_start, cols;
  p.by_rows(row_start, cols);
  int longest_row = 0;
  for (int r = 0; r < p.n; ++r) {
    longest_row = std::max(longest_row, row_start[r + 1] - row_start[r]);
    std::set<int> colours;
    for (int k = row_start[r]; k < row_start[r + 1]; ++k)
      EXPECT_TRUE(colours.insert(c.colour[cols[k]]).second) << "row " << r << " has two columns of one colour";
  }
  EXPECT_GE(c.colours, longest_row);
  ASSERT_EQ(static_cast<int>(c.columns.size()), p.n);
  for (int g = 0; g < c.colours; ++g)
    for (int k = c.group_start[g]; k < c.group_start[g + 1]; ++k) EXPECT_EQ(c.colour[c.columns[k]], g);
}

TEST(JacobianSparsity, ColouringOfIndependentCopiesNeedsNoMoreColoursThanOne) {
  auto one = compile(load_diagram_text(bench::actuator_array_xml(1, 1), kDiagrams + "/a.xml").diagram);
  auto many = compile(load_diagram_text(bench::actuator_array_xml(20, 1), kDiagrams + "/a.xml").diagram);
  SparsityPattern p1 = jacobian_sparsity(*one), p20 = jacobian_sparsity(*many);
  ASSERT_EQ(p20.n, 20 * p1.n);
  EXPECT_EQ(p20.nonzeros(), 20 * p1.nonzeros());
  ColumnColouring c1 = colour_columns(p1), c20 = colour_columns(p20);
  expect_valid_colouring(p1, c1);
  expect_valid_colouring(p20, c20);
  EXPECT_EQ(c20.colours, c1.colours);
  EXPECT_LT(c1.colours, p1.n);  // the colouring saves right-hand sides even for one

  auto chain = compile(mass_chain(30));
  SparsityPattern pc = jacobian_sparsity(*chain);
  ColumnColouring cc = colour_columns(pc);
  expect_valid_colouring(pc, cc);
  EXPECT_LE(cc.colours, 7);  // bandwidth 3 each way: at most 2*3+1
}

TEST(JacobianSparsity, PatternHelpers) {
  SparsityPattern p = SparsityPattern::from_entries(4, {{0, 3}, {2, 0}, {2, 0}, {1, 2}});
  EXPECT_EQ(p.nonzeros(), 4 + 3);
  EXPECT_TRUE(p.contains(0, 3));
  EXPECT_TRUE(p.contains(2, 0));
  EXPECT_TRUE(p.contains(3, 3));
  EXPECT_FALSE(p.contains(3, 0));
  EXPECT_EQ(p.upper_bandwidth(), 3);
  EXPECT_EQ(p.lower_bandwidth(), 2);
  SparsityPattern d = SparsityPattern::dense(3);
  EXPECT_EQ(d.nonzeros(), 9);
  EXPECT_EQ(colour_columns(d).colours, 3);
  EXPECT_EQ(colour_columns(SparsityPattern::from_entries(5, {})).colours, 1);
}

// The coloured Jacobian against the same differences taken one column at a time:
// within a colour, no column shares a row with another, so every entry must come
// out the same to rounding.
void expect_coloured_equals_dense(CompiledModel& m, const std::vector<double>& x, double t) {
  const int n = m.num_states();
  ColouredJacobian jac(jacobian_sparsity(m));
  auto f = [&](const double* xs, double* dx) { return m.compute_derivatives(t, xs, dx) ? 0 : 1; };
  std::vector<double> f0(n), inc(n), values(jac.pattern().nonzeros());
  ASSERT_EQ(f(x.data(), f0.data()), 0);
  for (int j = 0; j < n; ++j) inc[j] = 1e-7 * std::max(std::abs(x[j]), m.state_nominals()[j]);
  ASSERT_EQ(jac.evaluate(f, x.data(), f0.data(), inc.data(), values.data()), 0);

  std::vector<double> dense(static_cast<size_t>(n) * n), xp = x, fp(n);
  for (int j = 0; j < n; ++j) {
    xp[j] += inc[j];
    ASSERT_EQ(f(xp.data(), fp.data()), 0);
    xp[j] = x[j];
    for (int i = 0; i < n; ++i) dense[static_cast<size_t>(j) * n + i] = (fp[i] - f0[i]) / inc[j];
  }
  const SparsityPattern& p = jac.pattern();
  double largest = 0;
  for (double v : dense) largest = std::max(largest, std::abs(v));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double want = dense[static_cast<size_t>(j) * n + i];
      if (!p.contains(i, j)) {
        EXPECT_EQ(want, 0.0) << m.state_names()[i] << " / " << m.state_names()[j];
        continue;
      }
      auto at = std::lower_bound(p.rows.begin() + p.col_start[j], p.rows.begin() + p.col_start[j + 1], i);
      double got = values[static_cast<size_t>(at - p.rows.begin())];
      EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << m.state_names()[i] << " / " << m.state_names()[j];
    }
  EXPECT_GT(largest, 0.0);
}

TEST(ColouredJacobian, EqualsOneColumnAtATimeOnTheCascadeAndAnArray) {
  auto m = cascade_model();
  std::vector<double> x = m->initial_states(0);
  x[4] += 0.01;  // off the initial rest point
  expect_coloured_equals_dense(*m, x, 0.2);
  auto array = compile(load_diagram_text(bench::actuator_array_xml(3, 1), kDiagrams + "/a.xml").diagram);
  std::mt19937 rng(3);
  expect_coloured_equals_dense(*array, random_point(*array, array->initial_states(0), 0.05, rng), 0.2);
  auto chain = compile(mass_chain(8));
  expect_coloured_equals_dense(*chain, chain->initial_states(0), 0.0);
}

TEST(ColouredJacobian, PassesOnTheRightHandSidesFailure) {
  auto m = compile(mass_chain(2));
  ColouredJacobian jac(jacobian_sparsity(*m));
  std::vector<double> x = m->initial_states(0), f0(4), inc(4, 1e-6), values(jac.pattern().nonzeros());
  int calls = 0;
  auto failing = [&](const double*, double*) { return ++calls == 2 ? 7 : 0; };
  EXPECT_EQ(jac.evaluate(failing, x.data(), f0.data(), inc.data(), values.data()), 7);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace blocksim
