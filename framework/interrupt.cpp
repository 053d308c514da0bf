#include "framework/interrupt.h"

#include <atomic>

namespace blocksim {
namespace {
// Lock-free (checked below), hence usable from a signal handler.
std::atomic<int> pending_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace

void request_interrupt(int signal) noexcept { pending_signal.store(signal, std::memory_order_relaxed); }
int interrupt_signal() noexcept { return pending_signal.load(std::memory_order_relaxed); }
void clear_interrupt() noexcept { pending_signal.store(0, std::memory_order_relaxed); }

void throw_if_interrupted(const std::string& what) {
  if (const int signal = interrupt_signal()) throw Interrupted(signal, what);
}

}  // namespace blocksim
