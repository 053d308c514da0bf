// One editor run as it happens: the solver's thread writes the columns, each row and
// the final summary (or the error); any number of readers (server-sent-event
// streams) follow it from the start, each at its own pace, and may ask it to stop.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

namespace blocksim::serve {

class RunChannel {
 public:
  // --- the run's side ---
  void start(const std::vector<std::string>& columns, const std::vector<std::string>& units);
  // False once a stop was asked for: the simulator stops after this row.
  bool add_row(std::span<const double> row);
  // The end: {"summary": ...} when the run completed (or stopped, or the solver
  // failed: the summary says so), {"error": ...} when it could not start.
  void finish(nlohmann::json end);

  // --- a reader's side ---
  struct Cursor {
    bool columns_sent = false;
    size_t rows_sent = 0;
    bool end_sent = false;
  };
  // The server-sent events (`event: columns|rows|end`) past `cursor`, waiting up
  // to `wait` for news; "" when there is none yet. Advances the cursor.
  std::string next_events(Cursor& cursor, std::chrono::milliseconds wait);
  void request_stop() { stop_ = true; }
  bool finished() const;

 private:
  static constexpr size_t kRowsPerEvent = 2000;  // keeps one event under ~0.5 MB

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<bool> stop_{false};
  nlohmann::json columns_;           // {"columns", "units"}, null before start
  std::vector<double> values_;       // row-major
  size_t width_ = 0;
  nlohmann::json end_;               // null until finish
};

}  // namespace blocksim::serve
