// Test helper: compiles a diagram built in a test and simulates it on a uniform
// output grid with CVODE at a tight tolerance, for comparing a block's behaviour in a
// run with an analytic solution.
#pragma once

#include <gtest/gtest.h>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"

namespace blocksim::test_support {

inline SimulationResult simulate_diagram(Diagram d, double t_end, double output_interval, double rtol = 1e-9) {
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = output_interval;
  o.solver.rtol = rtol;
  SimulationResult r = simulate(*model, o);
  EXPECT_FALSE(r.failure) << *r.failure;
  return r;
}

}  // namespace blocksim::test_support
