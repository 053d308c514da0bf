// Checks a block's analytic partial derivatives (Block::partials) against central
// finite differences of its own outputs and derivatives, at the inputs and states a
// test set in the harness. The one checker every block's partials test uses.
#pragma once

#include <string>
#include <vector>

#include "framework/testing/block_harness.h"

namespace blocksim::testing {

// One line per entry where the analytic value and the central difference disagree
// ("d y[0] / d u[0]: analytic 2, central difference 2.1"); empty when all agree.
// Every entry is compared, so a partial the block forgot (analytic 0) is caught as
// well as a wrong one. Modes are held at those the block chose at the point (as
// the engine holds them while integrating). Each variable v is perturbed by
// h = step * |v| (step when v = 0); an entry agrees when
//   |analytic - fd| <= rtol * max(|analytic|, |fd|) + 1e3 * eps * |f| / h,
// the second term being the rounding noise of the difference quotient of f.
std::vector<std::string> partials_mismatches(BlockHarness& h, double t, double rtol = 1e-5,
                                             double step = 1e-6);

}  // namespace blocksim::testing
