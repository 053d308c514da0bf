// Runs many diagram runs on a pool of threads. Every run is an independent instance
// (its own parse, compiled model and SUNDIALS context), so the results do not depend
// on the number of threads; they come back in the order asked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/runner.h"

namespace blocksim {

struct BatchItem {
  std::optional<RunOutcome> outcome;  // absent when the run could not start
  std::string error;                  // the InputError text then
};

// jobs <= 0: one per hardware thread.
std::vector<BatchItem> run_batch(const std::vector<RunRequest>& requests, int jobs);

}  // namespace blocksim
