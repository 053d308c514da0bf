// Rows streamed to sinks (framework/simulation/row_sink.h): the same rows as the
// in-memory result, the grid of output times computed on demand, the CSV writer in
// chunks, the plot's min/max envelope, and a run stopped by an interrupt request.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <numbers>
#include <sstream>

#include "framework/interrupt.h"
#include "framework/io/csv_row_writer.h"
#include "framework/io/envelope.h"
#include "framework/io/output_files.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/progress.h"
#include "framework/simulation/simulation.h"
#include "framework/simulation/validate.h"

namespace blocksim {
namespace row_sink_test {

// u = sin(2 pi t) into an integrator: x = (1 - cos(2 pi t)) / (2 pi).
std::unique_ptr<CompiledModel> sine_into_integrator() {
  Diagram d("sine");
  d.add("Sine", "u", {{"amplitude", "1"}, {"frequency", "1"}});
  d.add("Integrator", "x");
  d.connect("u.y", "x");
  d.log("u.y", "u");
  d.log("x", "x");
  return compile(std::move(d));
}

SimulationOptions span(double t_end, double interval) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = interval;
  o.solver.rtol = 1e-9;  // the analytic values below to 1e-6
  return o;
}

// Counts what it is handed, to see the buffer's blocks.
struct CountingSink : RowSink {
  std::vector<std::string> columns, units;
  std::vector<double> rows;
  std::vector<std::size_t> blocks;
  void begin(const std::vector<std::string>& c, const std::vector<std::string>& u) override { columns = c, units = u; }
  void write(const double* r, std::size_t count) override {
    blocks.push_back(count);
    rows.insert(rows.end(), r, r + count * columns.size());
  }
};

TEST(OutputGrid, ComputesTheGridAndEndsAtTEnd) {
  // 0, 0.3, 0.6, 0.9 and then t_end = 1 (not a grid point): five rows.
  OutputGrid grid(span(1.0, 0.3));
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_DOUBLE_EQ(grid[3], 0.9);
  EXPECT_EQ(grid[4], 1.0);
  // t_end on the grid (within 1e-9 intervals) is the last row, exactly t_end.
  OutputGrid exact(span(1.0, 0.1));
  ASSERT_EQ(exact.size(), 11u);
  EXPECT_EQ(exact[10], 1.0);
  EXPECT_EQ(output_times(span(1.0, 0.3)), (std::vector<double>{0, 0.3, 0.6, 0.3 * 3, 1.0}));
}

TEST(RowSinks, StreamedRowsAreTheKeptRowsInBlocksOfTheBuffer) {
  auto model = sine_into_integrator();
  const SimulationOptions o = span(10.0, 1e-3);  // 10001 rows: two full blocks and a part
  SimulationResult kept = simulate(*model, o);
  CountingSink sink;
  SimulationResult streamed = simulate(*model, o, {&sink});
  EXPECT_TRUE(streamed.values.empty());
  EXPECT_EQ(streamed.rows(), 10001u);
  EXPECT_EQ(sink.columns, kept.columns);
  EXPECT_EQ(sink.units, (std::vector<std::string>{"s", "", ""}));
  EXPECT_EQ(sink.rows, kept.values);  // bit for bit
  EXPECT_EQ(sink.blocks, (std::vector<std::size_t>{RowBuffer::kRows, RowBuffer::kRows, 10001 - 2 * RowBuffer::kRows}));
  EXPECT_EQ(streamed.end_time, 10.0);
  EXPECT_NEAR(kept.column("x").back(), 0.0, 1e-6);  // whole periods: back to zero
}

TEST(RowSinks, ColumnsSinkKeepsOnlyTheNamedColumnsAndRefusesUnknownOnes) {
  auto model = sine_into_integrator();
  SimulationResult x_only;
  ColumnsSink sink(x_only, {"x"});
  simulate(*model, span(1.0, 0.25), {&sink});
  EXPECT_EQ(x_only.columns, (std::vector<std::string>{"time", "x"}));
  ASSERT_EQ(x_only.rows(), 5u);
  EXPECT_NEAR(x_only.column("x")[2], 1 / std::numbers::pi, 1e-6);  // (1 - cos pi) / (2 pi)
  SimulationResult none;
  ColumnsSink bad(none, {"y"});
  EXPECT_THAT([&] { simulate(*model, span(1.0, 0.25), {&bad}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("no logged column 'y' (columns: time, u, x)")));
}

TEST(CsvRowWriter, WritesWhatWriteCsvWritesWithAnOptionalUnitsRow) {
  auto model = sine_into_integrator();
  SimulationResult kept = simulate(*model, span(100.0, 1e-3));  // 100001 rows: several 1 MB chunks
  std::ostringstream whole, streamed, with_units;
  write_csv(whole, kept);
  {
    CsvRowWriter writer(streamed);
    simulate(*model, span(100.0, 1e-3), {&writer});
  }
  EXPECT_EQ(streamed.str(), whole.str());
  CsvRowWriter units(with_units, true);
  units.begin({"time", "x"}, {"s", "m"});
  const double row[2] = {0.5, 0.1};
  units.write(row, 1);
  units.flush();
  EXPECT_EQ(with_units.str(), "time,x\ns,m\n0.5,0.1\n");
}

TEST(EnvelopeSink, KeepsEachBucketsMinimumAndMaximumInTheirOrder) {
  EnvelopeSink envelope(0.0, 4.0, 2);  // buckets [0, 2) and [2, 4]
  envelope.begin({"time", "a", "b"}, {});
  // Bucket 0: a peaks at 9 then dips to -1; b only rises. Bucket 1: one row.
  const std::vector<double> rows{0.0, 0, 5,  0.5, 9, 6,  1.0, -1, 7,  1.5, 2, 8,  3.0, 4, 4,  5.0, 100, 100};
  envelope.write(rows.data(), 6);  // the last row is outside the span: left out
  const std::vector<double> expected{0.0, 9, 5,   // first time; a's maximum came first, b's minimum
                                     1.5, -1, 8,  // last time; the other extremes
                                     3.0, 4, 4};  // a bucket of one row: itself
  EXPECT_EQ(envelope.reduced_rows(), expected);
}

TEST(EnvelopeSink, AShortRunIsDrawnFromItsOwnSamplesAndALongOneFromTwoRowsPerColumn) {
  auto model = sine_into_integrator();
  EnvelopeSink short_run(0.0, 1.0, 1000);
  SimulationResult kept = simulate(*model, span(1.0, 0.01));
  simulate(*model, span(1.0, 0.01), {&short_run});
  EXPECT_EQ(short_run.reduced_rows(), kept.values);  // 101 rows, at most one per bucket
  EnvelopeSink long_run(0.0, 10.0, 100);
  simulate(*model, span(10.0, 1e-4), {&long_run});
  const std::vector<double> reduced = long_run.reduced_rows();
  ASSERT_EQ(reduced.size(), 100u * 2 * 3);
  // u's envelope reaches the sine's peaks, which a decimation to 200 rows would miss.
  double high = -1;
  for (std::size_t r = 0; r < reduced.size() / 3; ++r) high = std::max(high, reduced[r * 3 + 1]);
  EXPECT_NEAR(high, 1.0, 1e-6);
}

TEST(Interrupt, ARequestStopsTheRunKeepingTheRowsSoFar) {
  auto model = sine_into_integrator();
  request_interrupt(SIGTERM);
  SimulationResult r = simulate(*model, span(10.0, 1e-3));
  clear_interrupt();
  EXPECT_EQ(r.interrupted, SIGTERM);
  ASSERT_EQ(r.rows(), 1u);  // the row at t0 is recorded before the first step
  EXPECT_EQ(r.end_time, 0.0);
  EXPECT_FALSE(r.failure);
  SimulationResult again = simulate(*model, span(10.0, 1e-3));
  EXPECT_EQ(again.interrupted, 0);
  EXPECT_EQ(again.rows(), 10001u);
}

// More rows than a result may keep in memory (5e7): refused when simulate() gathers
// them, accepted when they stream to sinks (stopped here at once by a pending
// interrupt, so the test does not write 6e7 rows).
TEST(RowLimits, TheRowCapAppliesToKeptRowsNotToStreamedOnes) {
  auto model = sine_into_integrator();
  const SimulationOptions o = span(6000.0, 1e-4);  // 6e7 + 1 rows
  EXPECT_NO_THROW(validate(o));
  EXPECT_THAT([&] { simulate(*model, o); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "output_interval: the output grid has 6e+07 rows, more than the 5e+07 a result held in memory")));
  CountingSink streamed;
  request_interrupt(SIGINT);
  SimulationResult r = simulate(*model, o, {&streamed});
  clear_interrupt();
  EXPECT_EQ(r.interrupted, SIGINT);
  EXPECT_EQ(streamed.rows.size(), 3u);  // the row at t0
}

}  // namespace
}  // namespace blocksim

namespace blocksim {
namespace row_sink_test {

TEST(Progress, LineGivesTimeStepsRateAndTimeLeft) {
  // 12.5 s of 100 s simulated in 2 s of wall: 6.25 s/s, 87.5 s left -> 14 s.
  EXPECT_EQ(Progress::line(0, 100, 12.5, 3456, 2.0), "t = 12.5 s of 100 s (12%), 3456 steps, 6.25 s/s, ETA 14 s");
  EXPECT_EQ(Progress::line(0, 100, 0, 0, 0.0), "t = 0 s of 100 s (0%), 0 steps, 0 s/s, ETA ?");
}

}  // namespace
}  // namespace blocksim
