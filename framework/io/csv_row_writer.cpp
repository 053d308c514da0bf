#include "framework/io/csv_row_writer.h"

#include <charconv>

namespace blocksim {

CsvRowWriter::~CsvRowWriter() {
  try {
    flush();
  } catch (...) {  // the stream's state tells the owner (AtomicFile::finish) that writing failed
  }
}

void CsvRowWriter::begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) {
  width_ = columns.size();
  for (std::size_t c = 0; c < columns.size(); ++c) (chunk_ += c ? "," : "") += columns[c];
  chunk_ += '\n';
  if (units_row_) {
    for (std::size_t c = 0; c < columns.size(); ++c) (chunk_ += c ? "," : "") += c < units.size() ? units[c] : "";
    chunk_ += '\n';
  }
  chunk_.reserve(kChunkBytes + 32 * width_);
}

void CsvRowWriter::write(const double* rows, std::size_t count) {
  char buffer[32];
  for (std::size_t r = 0; r < count; ++r) {
    for (std::size_t c = 0; c < width_; ++c) {
      if (c) chunk_ += ',';
      const auto written = std::to_chars(buffer, buffer + sizeof buffer, rows[r * width_ + c]);
      chunk_.append(buffer, written.ptr);
    }
    chunk_ += '\n';
    if (chunk_.size() >= kChunkBytes) flush();
  }
}

void CsvRowWriter::flush() {
  out_.write(chunk_.data(), static_cast<std::streamsize>(chunk_.size()));
  chunk_.clear();
}

}  // namespace blocksim
