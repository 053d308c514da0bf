// Where the simulator's rows go. A run pushes its rows, in time order, in blocks of
// at most RowBuffer's capacity, to every sink it was given: the in-memory result
// (ResultSink) is one, the streaming file writers (framework/io/row_writers.h) and
// the plot's envelope (framework/io/envelope.h) others. So a run of 20 million
// rows needs memory for one block, not for the whole record, unless a sink keeps it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "framework/simulation/result.h"

namespace blocksim {

class RowSink {
 public:
  virtual ~RowSink() = default;
  // Once, before any row: the column names ("time" first) and their units.
  virtual void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) = 0;
  // `count` rows, row-major, columns.size() values each.
  virtual void write(const double* rows, std::size_t count) = 0;
};

// Keeps every row in a SimulationResult's values (what simulate() returns).
class ResultSink : public RowSink {
 public:
  explicit ResultSink(SimulationResult& result) : result_(result) {}
  void begin(const std::vector<std::string>&, const std::vector<std::string>&) override {}
  void write(const double* rows, std::size_t count) override {
    result_.values.insert(result_.values.end(), rows, rows + count * result_.columns.size());
  }

 private:
  SimulationResult& result_;
};

// Keeps only some columns of every row ("time" and those named, in the run's
// order) in `result`: what a figure computed from a whole record needs (run
// --metrics reads its signal and reference), at 8 bytes per row and column kept.
// begin() throws InputError for a name the run does not log.
class ColumnsSink : public RowSink {
 public:
  ColumnsSink(SimulationResult& result, std::vector<std::string> names) : result_(result), names_(std::move(names)) {}
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override;
  void write(const double* rows, std::size_t count) override;

 private:
  SimulationResult& result_;
  std::vector<std::string> names_;
  std::vector<std::size_t> picked_;  // indices into the run's row
  std::size_t width_ = 0;
};

// Rows gathered into a fixed block and handed to the sinks when it is full (and at
// the end), so a sink sees few large writes.
class RowBuffer {
 public:
  static constexpr std::size_t kRows = 4096;
  RowBuffer(std::size_t width, std::vector<RowSink*> sinks);
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units);  // every sink's
  double* next_row();  // room for one row, written by the caller
  void flush();        // hands the rows gathered to every sink
  std::size_t rows_written() const { return written_; }  // flushed and pending

 private:
  std::size_t width_;
  std::vector<RowSink*> sinks_;
  std::vector<double> block_;
  std::size_t pending_ = 0, written_ = 0;
};

}  // namespace blocksim
