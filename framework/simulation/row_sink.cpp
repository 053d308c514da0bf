#include "framework/simulation/row_sink.h"

#include <algorithm>

#include "framework/error.h"
#include "framework/text.h"

namespace blocksim {

void ColumnsSink::begin(const std::vector<std::string>& columns, const std::vector<std::string>&) {
  width_ = columns.size();
  result_.columns.clear();
  picked_.clear();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const bool wanted = c == 0 || std::find(names_.begin(), names_.end(), columns[c]) != names_.end();
    if (!wanted) continue;
    picked_.push_back(c);
    result_.columns.push_back(columns[c]);
  }
  for (const auto& name : names_)
    if (std::find(columns.begin(), columns.end(), name) == columns.end())
      throw InputError("no logged column '" + name + "' (columns: " + join(columns) + ")");
}

void ColumnsSink::write(const double* rows, std::size_t count) {
  for (std::size_t r = 0; r < count; ++r)
    for (std::size_t c : picked_) result_.values.push_back(rows[r * width_ + c]);
}

RowBuffer::RowBuffer(std::size_t width, std::vector<RowSink*> sinks)
    : width_(width), sinks_(std::move(sinks)), block_(kRows * width) {}

void RowBuffer::begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) {
  for (RowSink* sink : sinks_) sink->begin(columns, units);
}

double* RowBuffer::next_row() {
  if (pending_ == kRows) flush();
  ++written_;
  return block_.data() + width_ * pending_++;
}

void RowBuffer::flush() {
  if (pending_ == 0) return;
  for (RowSink* sink : sinks_) sink->write(block_.data(), pending_);
  pending_ = 0;
}

}  // namespace blocksim
