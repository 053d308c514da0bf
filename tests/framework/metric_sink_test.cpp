// The metrics of a run measured as its rows stream (framework/studies/metric_sink.h)
// against measure_metrics on the kept rows: the same figures to the last bit on the
// paper's E2 diagrams and on a delayed step, and the figures that cannot stream
// measured from the kept rows of a short run, refused with the reason on a long one.
#include "framework/studies/metric_sink.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace metric_sink_test {

using ::testing::HasSubstr;
const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams";

MetricRequest request(const std::string& set, std::optional<double> ref_value = {},
                      std::optional<double> step_time = {}) {
  return {set, "x", ref_value ? "" : "x_ref", ref_value, step_time};
}

double last_time(const SimulationOptions& o) {
  const OutputGrid grid(o);
  return grid[grid.size() - 1];
}

// Every request streamed through MetricSinks beside a ColumnsSink keeping every
// row, then measure_metrics on those rows: each figure bit for bit, and the step.
void expect_streamed_equals_in_memory(CompiledModel& model, const SimulationOptions& o,
                                      const std::vector<MetricRequest>& requests) {
  SimulationResult kept;
  ColumnsSink keep(kept, model.log_columns());
  std::vector<std::unique_ptr<MetricSink>> streams;
  std::vector<RowSink*> sinks{&keep};
  for (const auto& q : requests) {
    streams.push_back(std::make_unique<MetricSink>(q, last_time(o), 0));  // keeps no row
    sinks.push_back(streams.back().get());
  }
  const SimulationResult r = simulate(model, o, sinks);
  ASSERT_FALSE(r.failure) << *r.failure;
  for (size_t k = 0; k < requests.size(); ++k) {
    SCOPED_TRACE(requests[k].set + (requests[k].ref_value ? " against a constant" : "") +
                 (requests[k].step_time ? " from a given step" : ""));
    EXPECT_FALSE(streams[k]->keeps_rows());
    const MetricReport streamed = streams[k]->report();
    const MetricReport in_memory = measure_metrics(requests[k], kept);
    EXPECT_EQ(streamed.step.time, in_memory.step.time);
    EXPECT_EQ(streamed.step.final_value, in_memory.step.final_value);
    EXPECT_EQ(streamed.step_found, in_memory.step_found);
    ASSERT_EQ(streamed.values.size(), in_memory.values.size());
    for (size_t i = 0; i < streamed.values.size(); ++i) {
      SCOPED_TRACE(streamed.values[i].first);
      EXPECT_EQ(streamed.values[i].first, in_memory.values[i].first);
      ASSERT_EQ(streamed.values[i].second.has_value(), in_memory.values[i].second.has_value());
      if (streamed.values[i].second) {
        EXPECT_EQ(*streamed.values[i].second, *in_memory.values[i].second);
      }
    }
  }
}

TEST(MetricSink, TheE2DiagramsGiveTheInMemoryFiguresToTheLastBit) {
  for (const std::string name : {"closed_loop_cascade", "closed_loop_pid"}) {
    SCOPED_TRACE(name);
    LoadedDiagram loaded = load_diagram(kDiagrams + "/" + name + ".xml");
    SimulationOptions o = loaded.simulation;
    auto model = compile(std::move(loaded.diagram));
    // Against the logged reference, a constant, and a step given between two samples.
    expect_streamed_equals_in_memory(*model, o,
                                     {request("step"), request("tracking"), request("step", 0.3),
                                      request("tracking", 0.3, 0.2005), request("step", {}, 0.2005)});
  }
}

// A first-order lag behind a reference that steps from 0.1 to 1 at 0.5 s: the step is
// found in the reference as it streams, and in the short record (0.8 s) the
// steady-state window starts before it.
std::unique_ptr<CompiledModel> delayed_step(double final_value = 1.0) {
  Diagram d("delayed");
  d.add("Step", "r", {{"time", "0.5"}, {"initial", "0.1"}, {"final", std::to_string(final_value)}});
  d.add("TransferFunction", "lag", {{"num", "1"}, {"den", "0.05, 1"}});
  d.connect("r.y", "lag");
  d.log("lag.y", "x");
  d.log("r.y", "x_ref");
  return compile(std::move(d));
}

TEST(MetricSink, AStepFoundInTheReferenceGivesTheInMemoryFigures) {
  for (double t_end : {3.0, 0.8}) {
    SCOPED_TRACE(t_end);
    auto model = delayed_step();
    SimulationOptions o;
    o.t_end = t_end;
    o.output_interval = 1e-3;
    expect_streamed_equals_in_memory(*model, o, {request("step"), request("tracking"), request("step", {}, 0.4995)});
  }
}

TEST(MetricSink, AReferenceThatMovesAfterItsStepIsMeasuredFromTheKeptRowsOfAShortRun) {
  LoadedDiagram loaded = load_diagram(kDiagrams + "/tracking_cascade.xml");  // a sine reference
  SimulationOptions o = loaded.simulation;
  o.t_end = 2.0;
  auto model = compile(std::move(loaded.diagram));
  SimulationResult kept;
  ColumnsSink keep(kept, model->log_columns());
  MetricSink short_run(request("step"), last_time(o), 1000000), long_run(request("step"), last_time(o), 100);
  simulate(*model, o, {&keep, &short_run, &long_run});
  EXPECT_TRUE(short_run.keeps_rows());
  EXPECT_FALSE(long_run.keeps_rows());
  const MetricReport from_kept = short_run.report(), in_memory = measure_metrics(request("step"), kept);
  for (size_t i = 0; i < in_memory.values.size(); ++i)
    EXPECT_EQ(from_kept.values[i].second, in_memory.values[i].second) << in_memory.values[i].first;
  EXPECT_THAT([&] { long_run.report(); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("the step metrics of a run of more than 100 rows are measured as the rows stream, and "
                            "the reference 'x_ref' leaves the value it steps to later on")));
}

TEST(MetricSink, TheTravelSetKeepsItsColumnAndCallsMeasureMetrics) {
  auto model = delayed_step();
  SimulationOptions o;
  o.t_end = 2.0;
  SimulationResult kept;
  ColumnsSink keep(kept, model->log_columns());
  MetricSink travel({"travel", "x", "", {}, {}}, last_time(o), 10);
  simulate(*model, o, {&keep, &travel});
  EXPECT_TRUE(travel.keeps_rows());
  EXPECT_EQ(travel.report().values, measure_metrics({"travel", "x", "", {}, {}}, kept).values);
}

TEST(MetricSink, TooFewRowsAndAStepOutsideTheRecordAreTheInMemoryErrors) {
  MetricSink one_row(request("tracking"), 0.0, 0);
  one_row.begin({"time", "x", "x_ref"}, {"", "", ""});
  const double row[] = {0.0, 1.0, 2.0};
  one_row.write(row, 1);
  EXPECT_THROW(one_row.report(), std::invalid_argument);
  MetricSink late_step(request("step", {}, 5.0), 1.0, 0);
  late_step.begin({"time", "x", "x_ref"}, {"", "", ""});
  const double rows[] = {0.0, 0.0, 1.0, 1.0, 0.5, 1.0};
  late_step.write(rows, 2);
  EXPECT_THAT([&] { late_step.report(); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("the step time 5 s is outside the record [0, 1) s")));
}

}  // namespace
}  // namespace blocksim
