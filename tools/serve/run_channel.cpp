#include "tools/serve/run_channel.h"

#include <algorithm>

namespace blocksim::serve {

namespace {
std::string event(const char* name, const nlohmann::json& data) {
  // dump() never emits a raw newline, so the data is one `data:` line.
  return std::string("event: ") + name + "\ndata: " + data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
         "\n\n";
}
}  // namespace

void RunChannel::start(const std::vector<std::string>& columns, const std::vector<std::string>& units) {
  std::lock_guard lock(mutex_);
  columns_ = {{"columns", columns}, {"units", units}};
  width_ = columns.size();
  changed_.notify_all();
}

bool RunChannel::add_row(std::span<const double> row) {
  {
    std::lock_guard lock(mutex_);
    values_.insert(values_.end(), row.begin(), row.end());
  }
  changed_.notify_all();
  return !stop_;
}

void RunChannel::finish(nlohmann::json end) {
  std::lock_guard lock(mutex_);
  end_ = std::move(end);
  changed_.notify_all();
}

bool RunChannel::finished() const {
  std::lock_guard lock(mutex_);
  return !end_.is_null();
}

std::string RunChannel::next_events(Cursor& cursor, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  auto news = [&] {
    const size_t rows = width_ ? values_.size() / width_ : 0;
    return (!cursor.columns_sent && !columns_.is_null()) || rows > cursor.rows_sent ||
           (!cursor.end_sent && !end_.is_null());
  };
  changed_.wait_for(lock, wait, news);
  std::string out;
  if (!cursor.columns_sent && !columns_.is_null()) {
    out += event("columns", columns_);
    cursor.columns_sent = true;
  }
  const size_t rows = width_ ? values_.size() / width_ : 0;
  if (cursor.columns_sent && rows > cursor.rows_sent) {
    const size_t upto = std::min(rows, cursor.rows_sent + kRowsPerEvent);
    nlohmann::json batch = nlohmann::json::array();
    for (size_t r = cursor.rows_sent; r < upto; ++r)
      batch.push_back(std::vector<double>(values_.begin() + r * width_, values_.begin() + (r + 1) * width_));
    out += event("rows", batch);
    cursor.rows_sent = upto;
  }
  if (!cursor.end_sent && !end_.is_null() && cursor.rows_sent == rows) {
    out += event("end", end_);
    cursor.end_sent = true;
  }
  return out;
}

}  // namespace blocksim::serve
