#include "tools/cli/interrupts.h"

#include "framework/interrupt.h"

namespace blocksim::cli {
namespace {
extern "C" void record_interrupt(int signal) { request_interrupt(signal); }
}  // namespace

InterruptHandlers::InterruptHandlers() {
  clear_interrupt();
  struct sigaction action {};
  action.sa_handler = record_interrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a write or read under way when the signal comes carries on (the
  // outputs stay complete); the loops poll the request instead.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptHandlers::~InterruptHandlers() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int interrupted_exit_code(int signal) { return 128 + signal; }

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace blocksim::cli
