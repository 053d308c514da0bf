// SIGINT and SIGTERM while a command runs: the handler only records the request
// (framework/interrupt.h); the solver, the sweep, the tuner and the plot see it and
// stop, the command keeps what was computed, writes it completely, removes its
// temporary files and exits 128 + the signal (130, 143).
#pragma once

#include <signal.h>

#include <string>

namespace blocksim::cli {

// Installs the handlers for its lifetime, and restores the previous ones after.
class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// 128 + signal: the exit code of a command stopped by it.
int interrupted_exit_code(int signal);
// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

}  // namespace blocksim::cli
