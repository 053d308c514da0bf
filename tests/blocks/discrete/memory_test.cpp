#include "blocks/discrete/memory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "tests/blocks/simulate_diagram.h"

namespace blocksim::blocks {
namespace memory_test {

// A discrete diagram (no continuous states): the major steps are the sample hits,
// so Memory is a one-hit lag, y[k] = u[k-1], x0 before the first hit.
TEST(Memory, OnADiscreteRunItLagsOneSampleHit) {
  Diagram d("discrete_memory");
  d.add("Sine", "s", {{"frequency", "0.3"}});
  d.add("ZeroOrderHold", "zoh", {{"Ts", "0.1"}});
  d.add("Memory", "m", {{"x0", "5"}});
  d.connect("s.y", "zoh.u");
  d.connect("zoh", "m.u");
  d.log("zoh", "u");
  d.log("m", "y");
  const SimulationResult r = test_support::simulate_diagram(std::move(d), 2, 0.1);
  const auto t = r.column("time"), u = r.column("u"), y = r.column("y");
  ASSERT_EQ(t.size(), 21u);
  EXPECT_EQ(y[0], 5.0);
  for (size_t k = 1; k < t.size(); ++k) {
    EXPECT_NEAR(u[k], std::sin(2 * M_PI * 0.3 * 0.1 * static_cast<double>(k)), 1e-12);
    EXPECT_EQ(y[k], u[k - 1]) << "t = " << t[k];
  }
}

// A fixed-step run: the major steps are RK4's steps h, so y(t_k) = u(t_k - h) for
// u = t (a clock), and x0 at the start.
TEST(Memory, OnAFixedStepRunItLagsOneStep) {
  Diagram d("rk4_memory");
  d.add("Clock", "clock");
  d.add("Memory", "m", {{"x0", "-1"}});
  d.add("Integrator", "x");  // a state, so that RK4 steps
  d.connect("clock", "m.u");
  d.connect("m", "x.u");
  d.log("m", "y");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 0.5;
  o.output_interval = 0.01;
  o.solver.method = SolverMethod::Rk4;
  o.solver.fixed_step = 0.01;
  const SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  const auto t = r.column("time"), y = r.column("y");
  EXPECT_EQ(y[0], -1.0);
  for (size_t k = 1; k < t.size(); ++k) EXPECT_NEAR(y[k], t[k - 1], 1e-12) << "t = " << t[k];
}

// A Memory breaks an algebraic loop: x = u - 0.5 m, m = x at the previous step, on
// the discrete grid: x[k] = 1 - 0.5 x[k-1], x[0] = 1 - 0.5 x0, solved without IDA.
TEST(Memory, ALoopThroughAMemoryIsNotAlgebraic) {
  Diagram d("memory_loop");
  d.add("Constant", "one", {{"value", "1"}});
  d.add("ZeroOrderHold", "zoh", {{"Ts", "0.5"}});
  d.add("Sum", "x", {{"signs", "+-"}});
  d.add("Gain", "half", {{"K", "0.5"}});
  d.add("Memory", "m", {{"x0", "0"}});
  d.connect("one", "zoh.u");
  d.connect("zoh", "x.in1");
  d.connect("half", "x.in2");
  d.connect("x", "m.u");
  d.connect("m", "half.u");
  d.log("x", "x");
  auto model = compile(std::move(d));
  EXPECT_EQ(model->num_algebraic(), 0);
  SimulationOptions o;
  o.t_end = 3;
  o.output_interval = 0.5;
  const SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  double want = 1.0;  // x[0] = 1 - 0.5 * 0
  const auto x = r.column("x");
  for (size_t k = 0; k < x.size(); ++k) {
    EXPECT_NEAR(x[k], want, 1e-12) << "k = " << k;
    want = 1 - 0.5 * want;
  }
}

}  // namespace
}  // namespace blocksim::blocks
