// Shows simulated time and percent done on a terminal for runs longer than a couple
// of seconds; silent when disabled (output not a terminal).
#pragma once

#include <chrono>

namespace blocksim {

class Progress {
 public:
  Progress(double t0, double t_end, bool enabled);
  ~Progress();
  void update(double t);

 private:
  using Clock = std::chrono::steady_clock;
  double t0_, t_end_;
  bool enabled_;
  bool shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace blocksim
