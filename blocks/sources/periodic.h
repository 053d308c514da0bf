// Shared by the periodic sources (Pulse, Square, Sawtooth, RepeatingSequence): where
// t lies in its cycle, and the solver stops at the cycle's edges.
#pragma once

#include <span>
#include <vector>

namespace blocksim::blocks {

// (t - start)/period minus its whole part, in [0, 1). A time that is an edge up to
// rounding (start + k*period, computed by the caller with that very expression) is
// put at 0 of its new cycle, so the value after an edge is the one of the new cycle.
double cycle_fraction(double t, double start, double period);

// Appends start + (k + f)*period for every k and every fraction f in `fractions`
// ([0, 1)) that lies in [t0, t_end] and at or after `start`.
void cycle_edges(double start, double period, std::span<const double> fractions, double t0, double t_end,
                 std::vector<double>& times);

}  // namespace blocksim::blocks
