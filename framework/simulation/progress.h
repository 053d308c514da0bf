// The progress of one run on stderr: simulated time of the end, percent done,
// solver steps, rate (simulated seconds per wall second) and the time left (ETA).
// On a terminal it is one line, refreshed in place a few times a second after the
// first half second, and erased at the end; otherwise (`run --progress` into a log
// or a pipe) one line per second, each ending in a newline, so a reader sees whole
// lines. Silent when not enabled.
#pragma once

#include <chrono>
#include <string>

namespace blocksim {

class Progress {
 public:
  Progress(double t0, double t_end, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Whether a report is due now (cheap: call it before gathering what update shows).
  bool due() const;
  void update(double t, long steps);

  // The text of one report, for a run at t of [t0, t_end] after `elapsed` wall
  // seconds: "t = 12.5 s of 100 s (12%), 3456 steps, 6.25 s/s, ETA 14 s".
  static std::string line(double t0, double t_end, double t, long steps, double elapsed);

 private:
  using Clock = std::chrono::steady_clock;
  double t0_, t_end_;
  bool enabled_, terminal_;
  bool shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace blocksim
