// The tuner with its evaluations in batches, for evaluating points in parallel
// (across the ranks of an MPI job) with exactly the result of one point at a time.
//
// NLopt asks for one point at a time. Many of its points do not depend on the values
// before them: the centres of one DIRECT iteration's new rectangles, CRS2's random
// initial population, BOBYQA's first 2n+1 interpolation points. So minimize() is run
// with an objective that answers from the values known so far; at the first point it
// does not know, it guesses a value and goes on, collecting the unknown points it
// meets, until it has `batch_size` of them (or the search ends). The batch is
// evaluated together, and minimize() starts again from the beginning. The points
// after the first unknown one are speculation: when the guess changed the path they
// are evaluated in vain, but the path itself is only ever followed on known values,
// so the last pass, the one that meets no unknown point, is exactly the sequential
// search (same points, values, evaluation count and result; CRS2 included, since
// minimize() reseeds NLopt). A pass replays NLopt's own arithmetic only, which costs
// microseconds per evaluation against the milliseconds of a simulation.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "framework/studies/tuner.h"

namespace blocksim::cluster {

// Values and feasibility of every point (in parameter units), in order.
using BatchObjective =
    std::function<std::vector<std::pair<double, bool>>(const std::vector<std::vector<double>>& points)>;

struct BatchStats {
  int passes = 0;     // runs of minimize()
  int evaluated = 0;  // points evaluated, speculation included
};

// minimize() with batches of up to `batch_size` points; options.progress is called
// once per evaluation of the sequential search, in order. batch_size 1 is the plain
// sequential search.
TuneResult minimize_in_batches(const std::vector<TunedParameter>& parameters, const BatchObjective& objective,
                               const TunerOptions& options, size_t batch_size, BatchStats* stats = nullptr);

}  // namespace blocksim::cluster
