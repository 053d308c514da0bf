// Zero-crossing events in the pneumatic actuator (MODEL.md E1a): the piston's impact
// on the extended end stop is located where the trajectory reaches x = L, and the
// run with events follows the same trajectory as the one without.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/studies/runner.h"

namespace blocksim {
namespace pneumatic_events_test {

const std::string kOpenLoopStep = BLOCKSIM_SOURCE_DIR "/diagrams/open_loop_step.xml";
constexpr double kStroke = 0.5;

RunOutcome run(SimulationOverrides sim) {
  RunRequest r;
  r.diagram = kOpenLoopStep;
  r.simulation = std::move(sim);
  return run_diagram(r);
}

// The first event of the piston's extended stop, rising.
double impact_time(const SimulationResult& r) {
  for (const auto& e : r.events)
    if (e.block == "plant/piston" && e.surface == "extended_stop" && e.direction > 0) return e.time;
  ADD_FAILURE() << "no impact in the event log";
  return NAN;
}

// Where the sampled x crosses L, by linear interpolation between samples 1e-7 s apart.
double crossing_of_samples(const SimulationResult& r) {
  std::vector<double> t = r.column("time"), x = r.column("x");
  for (size_t i = 0; i + 1 < t.size(); ++i)
    if (x[i] < kStroke && x[i + 1] >= kStroke) return t[i] + (t[i + 1] - t[i]) * (kStroke - x[i]) / (x[i + 1] - x[i]);
  ADD_FAILURE() << "x never reaches L in the samples";
  return NAN;
}

std::vector<double> grid_around(double t, double half_width, double step) {
  std::vector<double> times;
  for (double s = -half_width; s <= half_width + step / 2; s += step) times.push_back(t + s);
  return times;
}

TEST(PneumaticEvents, EndStopImpactIsLocatedOnTheTrajectory) {
  RunOutcome o = run({});
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  // E1a: impact at about 0.78 s, the valve's sign change at the reversal (2 s), and the
  // release from the stop after it.
  ASSERT_EQ(o.result.events.size(), 3u);
  EXPECT_EQ(o.result.events[1].block, "plant/valve");
  EXPECT_EQ(o.result.events[1].surface, "u=0");
  EXPECT_EQ(o.result.events[1].time, 2.0);
  EXPECT_EQ(o.result.events[2].surface, "extended_stop");
  EXPECT_EQ(o.result.events[2].direction, -1);
  const double t_impact = impact_time(o.result);
  EXPECT_NEAR(t_impact, 0.779, 1e-3);

  // The same run also sampled every 1e-7 s around the event: its own trajectory
  // reaches L where the root was located (CVODE's root-finding), well within 1e-6 s.
  // (The 1 ms grid stays: CVODE's first step after each restart depends on the next
  // output time, so only then are the steps the same.)
  SimulationOverrides dense;
  std::vector<double> times = o.result.column("time"), extra = grid_around(t_impact, 2e-6, 1e-7);
  times.insert(times.end(), extra.begin(), extra.end());
  dense.output_times = times;
  RunOutcome d = run(dense);
  ASSERT_FALSE(d.result.failure) << *d.result.failure;
  EXPECT_NEAR(impact_time(d.result), t_impact, 1e-12);
  EXPECT_NEAR(crossing_of_samples(d.result), t_impact, 1e-6);
}

TEST(PneumaticEvents, EndStopImpactTimeMatchesAnAccurateReferenceWithin1us) {
  // Reference: no events, rtol 1e-10, x sampled every 1e-7 s around the impact.
  SimulationOverrides ref;
  ref.rtol = 1e-10;
  ref.no_zero_crossing = true;
  ref.t_end = 0.78;
  ref.output_times = grid_around(0.77905, 2e-5, 1e-7);
  RunOutcome r = run(ref);
  ASSERT_FALSE(r.result.failure) << *r.result.failure;
  const double t_ref = crossing_of_samples(r.result);
  // The event at rtol 1e-7: the location error is then the trajectory's, a few 1e-7 s.
  // (At the default rtol 1e-6 the trajectory itself is about 6e-6 s late at the stop,
  // with or without events.)
  SimulationOverrides ev;
  ev.rtol = 1e-7;
  ev.t_end = 0.8;
  RunOutcome e = run(ev);
  ASSERT_FALSE(e.result.failure) << *e.result.failure;
  EXPECT_NEAR(impact_time(e.result), t_ref, 1e-6);
}

TEST(PneumaticEvents, SameTrajectoryWithAndWithoutEvents) {
  RunOutcome with = run({});
  SimulationOverrides off;
  off.no_zero_crossing = true;
  RunOutcome without = run(off);
  ASSERT_FALSE(with.result.failure);
  ASSERT_FALSE(without.result.failure);
  EXPECT_TRUE(without.result.events.empty());
  EXPECT_EQ(with.result.rows(), without.result.rows());
  // Within the tolerances the baseline cross-check uses: x within 10 um, the
  // pressures within 200 Pa, the velocity within 1 mm/s.
  for (const auto& [column, tol] : std::vector<std::pair<std::string, double>>{
           {"x", 1e-5}, {"v", 1e-3}, {"PA", 200}, {"PB", 200}}) {
    std::vector<double> a = with.result.column(column), b = without.result.column(column);
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    EXPECT_LT(worst, tol) << column;
  }
}

// The closed loops keep their solution with detection on: E3 tracking (the PID loop
// starts with e = 0, so the valve's surface u is exactly zero at the start and its
// mode must follow u's first move, not wait for a crossing), and the E2 step.
double rmse(const SimulationResult& r) {
  std::vector<double> t = r.column("time"), e = r.column("e");
  double integral = 0;
  for (size_t i = 0; i + 1 < t.size(); ++i) integral += 0.5 * (e[i] * e[i] + e[i + 1] * e[i + 1]) * (t[i + 1] - t[i]);
  return std::sqrt(integral / (t.back() - t.front()));
}

TEST(PneumaticEvents, ClosedLoopsGiveTheSameResponseWithAndWithoutEvents) {
  for (const char* diagram : {"tracking_pid.xml", "tracking_cascade.xml"}) {
    RunRequest on, off;
    on.diagram = off.diagram = BLOCKSIM_SOURCE_DIR "/diagrams/" + std::string(diagram);
    on.load.overrides = off.load.overrides = {{"f", "0.5"}, {"amp", "0.1"}};
    off.simulation.no_zero_crossing = true;
    RunOutcome a = run_diagram(on), b = run_diagram(off);
    ASSERT_FALSE(a.result.failure) << *a.result.failure;
    ASSERT_FALSE(b.result.failure) << *b.result.failure;
    EXPECT_GT(a.result.events.size(), 50u) << diagram;
    EXPECT_EQ(a.result.mode_repairs, 0) << diagram;
    EXPECT_NEAR(rmse(a.result), rmse(b.result), 1e-3 * rmse(b.result)) << diagram;  // 12.64 / 5.87 mm
    std::vector<double> xa = a.result.column("x"), xb = b.result.column("x");
    double worst = 0;
    for (size_t i = 0; i < xa.size(); ++i) worst = std::max(worst, std::abs(xa[i] - xb[i]));
    EXPECT_LT(worst, 1e-4) << diagram;
  }
}

}  // namespace
}  // namespace blocksim
