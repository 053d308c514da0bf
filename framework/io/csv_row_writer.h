// The CSV of a run, streamed: header "time,col,...", optionally a second header line
// with the units ("s,m,..."; `--units-row`), then one line per row, each value in
// the shortest text that reads back as the same double (std::to_chars' round
// trip: up to 17 significant digits, fewer where they suffice; written by
// framework/io/shortest_double.h, the same text at a third of the cost). Rows are formatted
// into a chunk of about 1 MB that is written when full, so the memory does not grow
// with the run.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "framework/simulation/row_sink.h"

namespace blocksim {

class CsvRowWriter : public RowSink {
 public:
  explicit CsvRowWriter(std::ostream& out, bool units_row = false) : out_(out), units_row_(units_row) {}
  ~CsvRowWriter() override;
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override;
  void write(const double* rows, std::size_t count) override;
  void flush();  // writes the chunk gathered so far

 private:
  static constexpr std::size_t kChunkBytes = 1 << 20;
  std::ostream& out_;
  bool units_row_;
  std::size_t width_ = 0;
  std::size_t row_room_ = 0;  // the most one row can take, scratch included
  std::vector<char> chunk_;   // sized once by begin()
  std::size_t used_ = 0;
};

}  // namespace blocksim
