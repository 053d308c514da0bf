// Command-line syntax of `blocksim fit`: --match, --target and the experiments'
// data:, match:, target:, signal:, ref: items. Malformed text is an InputError naming
// the option.
#pragma once

#include <string>
#include <vector>

#include "framework/studies/fit_residuals.h"

namespace blocksim::cli {

// SIGNAL=COLUMN, SIGNAL=COLUMN:NOISE (the noise level, in the signal's unit) or
// SIGNAL=COLUMN:weight=W (NOISE = 1/W).
SignalMatch parse_match(const std::string& text, const std::string& option = "--match");

// "KEY=VALUE[:SCALE], KEY=VALUE[:SCALE], ..." (the scale defaults to |VALUE|, or 1
// when VALUE is 0); every KEY a metric key (metric_target_keys()).
std::vector<MetricTarget> parse_targets(const std::string& text, const std::string& option = "--target");

}  // namespace blocksim::cli
