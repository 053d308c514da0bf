#include "framework/io/csv_row_writer.h"

#include <algorithm>

#include "framework/io/shortest_double.h"

namespace blocksim {

CsvRowWriter::~CsvRowWriter() {
  try {
    flush();
  } catch (...) {  // the stream's state tells the owner (AtomicFile::finish) that writing failed
  }
}

void CsvRowWriter::begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) {
  width_ = columns.size();
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) (header += c ? "," : "") += columns[c];
  header += '\n';
  if (units_row_) {
    for (std::size_t c = 0; c < columns.size(); ++c) (header += c ? "," : "") += c < units.size() ? units[c] : "";
    header += '\n';
  }
  // Room for a full chunk and one row more, each value at most kShortestDoubleRoom
  // with its comma: rows are written in place, and write_shortest may scribble past
  // its text, never past its room.
  row_room_ = width_ * (kShortestDoubleRoom + 1) + 1;
  chunk_.resize(std::max(kChunkBytes, header.size()) + row_room_);
  header.copy(chunk_.data(), header.size());
  used_ = header.size();
}

void CsvRowWriter::write(const double* rows, std::size_t count) {
  for (std::size_t r = 0; r < count; ++r) {
    char* p = chunk_.data() + used_;
    const double* row = rows + r * width_;
    for (std::size_t c = 0; c < width_; ++c) {
      if (c) *p++ = ',';
      p = write_shortest(p, row[c]);
    }
    *p++ = '\n';
    used_ = static_cast<std::size_t>(p - chunk_.data());
    if (used_ >= kChunkBytes) flush();
  }
}

void CsvRowWriter::flush() {
  out_.write(chunk_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

}  // namespace blocksim
