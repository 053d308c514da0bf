// The shipped diagrams (MODEL.md section 3): each runs, logs exactly the columns the
// issue names, takes ML and the actuator's parameters by --set, and shows the
// behaviour its experiment is about.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/error.h"
#include "framework/studies/runner.h"

namespace blocksim {
namespace shipped_diagrams_test {

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams/";
const std::vector<std::string> kOpenLoopColumns{"time", "X", "u", "x", "v", "PA", "PB", "mA", "mB", "Ff"};

RunOutcome run(const std::string& diagram, std::vector<std::pair<std::string, std::string>> sets = {},
               std::optional<double> t_end = std::nullopt) {
  RunRequest r;
  r.diagram = kDiagrams + diagram;
  r.load.overrides = std::move(sets);
  r.simulation.t_end = t_end;
  return run_diagram(r);
}

double at(const SimulationResult& r, const std::string& column, double t) {
  auto time = r.column("time");
  auto values = r.column(column);
  for (size_t i = 0; i < time.size(); ++i)
    if (std::abs(time[i] - t) < 1e-9) return values[i];
  throw std::out_of_range("no sample at t");
}

struct Case {
  std::string file;
  bool closed_loop;
  double t_end;
};

// Names the case in test listings (gtest would otherwise print its bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class ShippedDiagram : public ::testing::TestWithParam<Case> {};

TEST_P(ShippedDiagram, RunsToTheEndWithTheNamedColumnsInSiUnits) {
  const Case& c = GetParam();
  RunOutcome o = run(c.file);
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  std::vector<std::string> expected = kOpenLoopColumns;
  if (c.closed_loop) expected.insert(expected.end(), {"x_ref", "e"});
  EXPECT_EQ(o.result.columns, expected);
  EXPECT_DOUBLE_EQ(o.result.column("time").back(), c.t_end);
  EXPECT_EQ(o.result.rows(), static_cast<size_t>(std::lround(c.t_end / 1e-3)) + 1);  // 1 ms grid
  const std::vector<std::string> units{"s", "m", "V", "m", "m/s", "Pa", "Pa", "kg/s", "kg/s", "N", "m", "m"};
  for (size_t i = 0; i < o.units.size(); ++i) EXPECT_EQ(o.units[i], units[i]) << o.result.columns[i];
  // The piston stays within the stroke (end stops give way by well under a millimetre).
  for (double x : o.result.column("x")) {
    ASSERT_GT(x, -1e-3);
    ASSERT_LT(x, 0.5 + 1e-3);
  }
  // Absolute pressures stay near [Pa, Ps]: a chamber fed only through the valve can
  // leave that range only while the moving load compresses or expands it faster than
  // the orifice can equalise (a few percent at 1 Hz), never by a factor.
  for (const char* p : {"PA", "PB"})
    for (double v : o.result.column(p)) {
      ASSERT_GT(v, 0.8e5) << p;
      ASSERT_LT(v, 5.0e5 * 1.1) << p;
    }
  if (c.closed_loop) {
    auto x = o.result.column("x"), xr = o.result.column("x_ref"), e = o.result.column("e");
    for (size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(e[i], xr[i] - x[i], 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllExperiments, ShippedDiagram,
                         ::testing::Values(Case{"open_loop_step.xml", false, 4}, Case{"open_loop_sine.xml", false, 6},
                                           Case{"closed_loop_pid.xml", true, 15},
                                           Case{"closed_loop_cascade.xml", true, 10},
                                           Case{"tracking_pid.xml", true, 10}, Case{"tracking_cascade.xml", true, 10},
                                           Case{"varying_frequency_pid.xml", true, 30},
                                           Case{"varying_frequency_cascade.xml", true, 30}),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.file.substr(0, p.param.file.size() - 4); });

TEST(OpenLoopStep, RestsUntilTheStepThenExtendsIntoTheStopAndReverses) {
  RunOutcome o = run("open_loop_step.xml");
  const SimulationResult& r = o.result;
  EXPECT_EQ(at(r, "u", 0.05), 0.0);
  EXPECT_EQ(at(r, "x", 0.1), 0.25);  // valve closed until the edge: nothing moves
  EXPECT_EQ(at(r, "u", 0.1), 2.0);
  EXPECT_EQ(at(r, "u", 2.0), -2.0);
  // X = Cv*u (MODEL.md 1.2).
  EXPECT_NEAR(at(r, "X", 1.0), 3.158e-4 * 2.0, 1e-15);
  EXPECT_GT(at(r, "x", 1.5), 0.5 - 1e-3);  // on the far stop before the reversal
  EXPECT_LT(at(r, "x", 4.0), at(r, "x", 2.5));  // moving back after it
  EXPECT_GT(at(r, "mA", 0.2), 0.0);              // filling A while u > 0
  EXPECT_LT(at(r, "mB", 0.2), 0.0);              // B exhausting
}

TEST(OpenLoopStep, HeavierLoadMovesLaterWithTheSamePush) {
  RunOutcome light = run("open_loop_step.xml", {{"ML", "2.5"}}, 0.5);
  RunOutcome heavy = run("open_loop_step.xml", {{"ML", "8"}}, 0.5);
  EXPECT_GT(at(light.result, "x", 0.4) - 0.25, 1.5 * (at(heavy.result, "x", 0.4) - 0.25));
}

TEST(Actuator, EveryCanonicalParameterCanBeSetOnTheSubsystem) {
  // MODEL.md section 2, each with a harmless value (its canonical one, written anew).
  const std::vector<std::pair<std::string, std::string>> canonical{
      {"k", "1.4"},        {"R", "287"},       {"T", "293.15"},   {"Pa", "1e5"},   {"Ps", "5e5"},
      {"Cf", "0.75"},      {"Cv", "3.158e-4"}, {"umax", "10"},    {"L", "0.5"},    {"d", "0.015"},
      {"drod", "0.006"},   {"V0A", "5e-6"},    {"V0B", "5e-6"},   {"Mp", "0.15"},  {"ML", "2.5"},
      {"FL", "0"},         {"sigma0", "1e5"},  {"sigma1", "500"}, {"B", "10"},     {"Fc", "4"},
      {"Fs", "6"},         {"vs", "0.01"},     {"kstop", "1e6"},  {"cstop", "3e3"}, {"r_lam", "0.999"}};
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& [name, value] : canonical) sets.emplace_back("plant/" + name, value);
  RunOutcome reference = run("open_loop_step.xml", {}, 0.3);
  RunOutcome same = run("open_loop_step.xml", sets, 0.3);
  EXPECT_EQ(same.result.values, reference.result.values);
}

TEST(Actuator, SupplyPressureOverrideReachesTheChamber) {
  RunOutcome o = run("open_loop_step.xml", {{"plant/Ps", "6e5"}}, 1.5);
  EXPECT_GT(at(o.result, "PA", 1.5), 5.5e5);  // on the stop, A charges up to the new supply
}

TEST(Actuator, UnknownSubsystemParameterIsRejected) {
  EXPECT_THAT([] { run("open_loop_step.xml", {{"plant/Psupply", "6e5"}}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("no parameter 'Psupply'")));
}

TEST(Tracking, ReferenceIsTheSineOfTheRequestedFrequencyAndAmplitude) {
  RunOutcome o = run("tracking_cascade.xml", {{"f", "0.2"}, {"amp", "0.05"}}, 2);
  auto t = o.result.column("time"), xr = o.result.column("x_ref");
  for (size_t i = 0; i < t.size(); i += 97) EXPECT_NEAR(xr[i], 0.25 + 0.05 * std::sin(2 * M_PI * 0.2 * t[i]), 1e-12);
}

TEST(Tracking, CascadeTracksBetterThanClassicalPid) {
  // The paper's central claim, for its headline case (0.5 Hz, 2.5 kg).
  RunOutcome cascade = run("tracking_cascade.xml");
  RunOutcome pid = run("tracking_pid.xml");
  auto rms = [](const SimulationResult& r) {
    double s = 0;
    for (double e : r.column("e")) s += e * e;
    return std::sqrt(s / static_cast<double>(r.rows()));
  };
  EXPECT_LT(rms(cascade.result), 0.7 * rms(pid.result));
}

TEST(VaryingFrequency, ReferenceIsPhaseContinuousAtTheSwitches) {
  RunOutcome o = run("varying_frequency_cascade.xml", {}, 21);
  for (double ts : {10.0, 20.0}) {
    double before = at(o.result, "x_ref", ts - 1e-3), edge = at(o.result, "x_ref", ts),
           after = at(o.result, "x_ref", ts + 1e-3);
    // No jump: neighbouring samples differ by at most |dx/dt|max * dt = 0.1*2*pi*1 Hz * 1 ms.
    EXPECT_LT(std::abs(edge - before), 0.1 * 2 * M_PI * 1e-3 * 1.01);
    EXPECT_LT(std::abs(after - edge), 0.1 * 2 * M_PI * 1e-3 * 1.01);
  }
  // 0.2 Hz for the first 10 s: two whole periods, back to the centre, rising.
  EXPECT_NEAR(at(o.result, "x_ref", 10.0), 0.25, 1e-9);
}

}  // namespace
}  // namespace blocksim
