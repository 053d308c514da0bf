// Runs many diagram runs on a pool of threads. Every run is an independent instance
// (its own parse, compiled model and SUNDIALS context), so the results do not depend
// on the number of threads; they come back in the order asked.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/studies/runner.h"

namespace blocksim {

struct BatchItem {
  std::optional<RunOutcome> outcome;  // absent when the run could not start
  std::string error;                  // the InputError text then
};

// jobs <= 0: one per hardware thread.
std::vector<BatchItem> run_batch(const std::vector<RunRequest>& requests, int jobs);

// The number of threads `jobs` asks for: itself when positive, else one per hardware thread.
int resolve_jobs(int jobs);

// Calls fn(i) for every i in [0, n) on min(resolve_jobs(jobs), n) threads, the caller
// being one of them; items are handed out in increasing order. fn must not throw.
void parallel_for(size_t n, int jobs, const std::function<void(size_t)>& fn);

}  // namespace blocksim
