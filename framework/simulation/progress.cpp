#include "framework/simulation/progress.h"

#include <cstdio>

namespace blocksim {

Progress::Progress(double t0, double t_end, bool enabled)
    : t0_(t0), t_end_(t_end), enabled_(enabled), start_(Clock::now()), last_(start_) {}

Progress::~Progress() {
  if (shown_) std::fprintf(stderr, "\r%60s\r", "");
}

void Progress::update(double t) {
  if (!enabled_) return;
  auto now = Clock::now();
  if (now - start_ < std::chrono::seconds(2) || now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  shown_ = true;
  double pct = t_end_ > t0_ ? 100.0 * (t - t0_) / (t_end_ - t0_) : 100.0;
  std::fprintf(stderr, "\rblocksim: t = %.4g s of %.4g s (%3.0f%%)", t, t_end_, pct);
  std::fflush(stderr);
}

}  // namespace blocksim
