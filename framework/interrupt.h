// A process-wide request to stop, set by a signal handler (SIGINT, SIGTERM) and read
// by the long loops (the solver's steps, the simulator's output times, a sweep's
// next run, the tuner's next evaluation, the wait for gnuplot). Setting it is one
// lock-free atomic store, so it is safe inside a signal handler; everything else
// (stopping, writing what was computed, removing temporary files) happens in the
// loops that see it, outside the handler.
#pragma once

#include <stdexcept>
#include <string>

namespace blocksim {

// Asks every loop to stop; `signal` (SIGINT, SIGTERM) says why. Async-signal-safe.
void request_interrupt(int signal) noexcept;
// The signal of the pending request, 0 when none.
int interrupt_signal() noexcept;
inline bool interrupt_requested() noexcept { return interrupt_signal() != 0; }
// Forgets the request (tests, and an embedding program that carries on).
void clear_interrupt() noexcept;

// Thrown where work stops on a request (a sweep's runs not started, the plot).
// Exit code 128 + signal (130 for SIGINT, 143 for SIGTERM).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal, const std::string& what = "interrupted")
      : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted when a request is pending; `what` says what was stopped.
void throw_if_interrupted(const std::string& what = "interrupted");

}  // namespace blocksim
