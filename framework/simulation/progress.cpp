#include "framework/simulation/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace blocksim {

Progress::Progress(double t0, double t_end, bool enabled)
    : t0_(t0),
      t_end_(t_end),
      enabled_(enabled),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (shown_ && terminal_) std::fprintf(stderr, "\r%79s\r", "");
}

std::string Progress::line(double t0, double t_end, double t, long steps, double elapsed) {
  const double span = t_end - t0, done = t - t0;
  const double pct = span > 0 ? 100.0 * done / span : 100.0;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;  // simulated seconds per wall second
  char eta[32] = "ETA ?";
  if (rate > 0) std::snprintf(eta, sizeof eta, "ETA %.0f s", std::ceil((t_end - t) / rate));
  char text[160];
  std::snprintf(text, sizeof text, "t = %.4g s of %.4g s (%.0f%%), %ld steps, %.3g s/s, %s", t, t_end, pct, steps,
                rate, eta);
  return text;
}

bool Progress::due() const {
  if (!enabled_) return false;
  const auto now = Clock::now();
  // A terminal line is refreshed often; a log gets a line a second.
  const auto first = terminal_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(200);
  const auto every = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(1000);
  return now - start_ >= first && (!shown_ || now - last_ >= every);
}

void Progress::update(double t, long steps) {
  if (!due()) return;
  const auto now = Clock::now();
  last_ = now;
  shown_ = true;
  const std::string text = line(t0_, t_end_, t, steps, std::chrono::duration<double>(now - start_).count());
  if (terminal_) std::fprintf(stderr, "\rblocksim: %-69s", text.c_str());
  else std::fprintf(stderr, "blocksim: progress: %s\n", text.c_str());
  std::fflush(stderr);
}

}  // namespace blocksim
