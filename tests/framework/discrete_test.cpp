// Discrete blocks and multi-rate diagrams against hand-computed sequences; the solver
// stops at sample hits; rate transitions are explicit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace discrete_test {

using ::testing::HasSubstr;

SimulationOptions options(double t_end, double interval) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = interval;
  return o;
}

void expect_sequence(const std::vector<double>& got, const std::vector<double>& want, double tol = 1e-12) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(got[k], want[k], tol) << "k = " << k;
}

TEST(Discrete, ZeroOrderHoldAndUnitDelayOfAClock) {
  Diagram d("hold_delay");
  d.add("Clock", "t");
  d.add("ZeroOrderHold", "zoh", {{"Ts", "0.1"}});
  d.add("UnitDelay", "delay", {{"Ts", "0.1"}, {"x0", "5"}});
  d.connect("t", "zoh.u");
  d.connect("zoh", "delay.u");
  d.log("zoh", "zoh");
  d.log("delay", "delay");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(0.5, 0.05));
  ASSERT_FALSE(r.failure) << *r.failure;
  // Held between hits; at a hit the new value (the right limit).
  expect_sequence(r.column("zoh"), {0, 0, 0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.4, 0.4, 0.5});
  expect_sequence(r.column("delay"), {5, 5, 0, 0, 0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.4});
  EXPECT_EQ(r.sample_hits, 6);
}

// u[k] = 0.1 k (a held clock), K = 2, Ts = 0.1: K*Ts*u[k] = 0.02 k.
TEST(Discrete, DiscreteIntegratorMethods) {
  Diagram d("integrators");
  d.add("Clock", "t");
  d.add("ZeroOrderHold", "u", {{"Ts", "0.1"}});
  d.connect("t", "u.u");
  for (const char* m : {"forward-euler", "backward-euler", "trapezoidal"}) {
    d.add("DiscreteIntegrator", m, {{"Ts", "0.1"}, {"K", "2"}, {"method", m}});
    d.connect("u", std::string(m) + ".u");
    d.log(m, m);
  }
  d.add("DiscreteIntegrator", "limited", {{"Ts", "0.1"}, {"K", "2"}, {"upper", "0.1"}});
  d.connect("u", "limited.u");
  d.log("limited", "limited");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(0.5, 0.1));
  ASSERT_FALSE(r.failure) << *r.failure;
  // forward:  y = x, x += 0.02k           -> 0, 0, 0.02, 0.06, 0.12, 0.20
  // backward: y = x + 0.02k, x = y        -> 0, 0.02, 0.06, 0.12, 0.20, 0.30
  // trapezoid: y = x + 0.01k, x = y + 0.01k -> 0.01 k^2 (exact for a ramp)
  expect_sequence(r.column("forward-euler"), {0, 0, 0.02, 0.06, 0.12, 0.20});
  expect_sequence(r.column("backward-euler"), {0, 0.02, 0.06, 0.12, 0.20, 0.30});
  expect_sequence(r.column("trapezoidal"), {0, 0.01, 0.04, 0.09, 0.16, 0.25});
  expect_sequence(r.column("limited"), {0, 0, 0.02, 0.06, 0.1, 0.1});
}

// e[k] = 0.01 k, Kp = 2, Ki = 10, Kd = 0.1, N = 50, Ts = 0.01 (Ts*N = 0.5). By hand, k = 1:
// backward Euler F1 = (F0 + 0.5*Kd*e1)/1.5 = 3.333e-4 (F0 = Kd*e0 = 0), D1 = N*(Kd*e1 - F1)
// = 0.0333, I1 = I0 + Ts*Ki*e0 = 0, u1 = Kp*e1 + I1 + D1 = 0.05333; Tustin F1 =
// (0.75*F0 + 0.25*Kd*(e1 + e0))/1.25 = 2e-4, D1 = 0.04, u1 = 0.06. Later terms likewise.
TEST(Discrete, DiscretePidMatchesTheHandComputedSequence) {
  Diagram d("dpid");
  d.add("Clock", "t");
  d.add("ZeroOrderHold", "e", {{"Ts", "0.01"}});
  d.connect("t", "e.u");
  const std::map<std::string, std::string> gains{{"Kp", "2"}, {"Ki", "10"}, {"Kd", "0.1"}, {"N", "50"}, {"Ts", "0.01"}};
  auto with = [&](std::map<std::string, std::string> extra) {
    extra.insert(gains.begin(), gains.end());
    return extra;
  };
  d.add("DiscretePID", "be", with({}));
  d.add("DiscretePID", "tustin", with({{"derivative", "tustin"}}));
  d.add("DiscretePID", "limited", with({{"umax", "0.05"}}));
  for (const char* b : {"be", "tustin", "limited"}) {
    d.connect("e", std::string(b) + ".e");
    d.log(std::string(b) + ".u", b);
    d.log(std::string(b) + ".u_unsat", std::string(b) + "_unsat");
  }
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(0.05, 0.01));
  ASSERT_FALSE(r.failure) << *r.failure;
  expect_sequence(r.column("be"), {0, 0.053333333333333, 0.096555555555556, 0.13337037037037, 0.166246913580247,
                                   0.196831275720165},
                  1e-12);
  expect_sequence(r.column("tustin"), {0, 0.06, 0.105, 0.1414, 0.17304, 0.202224}, 1e-12);
  // Saturated at 0.05 from k = 1: back-calculation (Kb = 1) bleeds the integral.
  expect_sequence(r.column("limited"), {0, 0.05, 0.05, 0.05, 0.05, 0.05});
  expect_sequence(r.column("limited_unsat"), {0, 0.053333333333333, 0.096522222222222, 0.132871814814815,
                                              0.164919639876543, 0.194354805617695},
                  1e-12);
}

// 1/(z - 0.5): y[k] = 0.5 y[k-1] + u[k-1]; z/(z - 0.5): y[k] = 0.5 y[k-1] + u[k]. u = 1.
TEST(Discrete, DiscreteTransferFunctionSequences) {
  Diagram d("dtf");
  d.add("Constant", "one", {{"value", "1"}});
  d.add("DiscreteTransferFunction", "strict", {{"num", "[1]"}, {"den", "[1 -0.5]"}, {"Ts", "1"}});
  d.add("DiscreteTransferFunction", "proper", {{"num", "[1 0]"}, {"den", "[1 -0.5]"}, {"Ts", "1"}});
  d.add("DiscreteTransferFunction", "second", {{"num", "[0.5 0]"}, {"den", "[1 -1 0.25]"}, {"Ts", "1"}});
  d.connect("one", "strict.u");
  d.connect("one", "proper.u");
  d.connect("one", "second.u");
  d.log("strict", "strict");
  d.log("proper", "proper");
  d.log("second", "second");
  auto model = compile(std::move(d));
  EXPECT_FALSE(model->diagram().blocks()[1].block->feeds_through(0, 0));
  EXPECT_TRUE(model->diagram().blocks()[2].block->feeds_through(0, 0));
  SimulationResult r = simulate(*model, options(4, 1));
  ASSERT_FALSE(r.failure) << *r.failure;
  expect_sequence(r.column("strict"), {0, 1, 1.5, 1.75, 1.875});
  expect_sequence(r.column("proper"), {1, 1.5, 1.75, 1.875, 1.9375});
  // y[k] = y[k-1] - 0.25 y[k-2] + 0.5 u[k-1]: 0, 0.5, 1, 1.375, 1.625
  expect_sequence(r.column("second"), {0, 0.5, 1, 1.375, 1.625});
}

// Two rates: a 0.1 s hold of the clock, a RateTransition to 0.25 s and a 0.25 s
// delay after it, plus a 0.3 s hold with offset 0.05 of the clock.
TEST(Discrete, SeveralRatesInOneDiagram) {
  Diagram d("multirate");
  d.add("Clock", "t");
  d.add("ZeroOrderHold", "fast", {{"Ts", "0.1"}});
  d.add("RateTransition", "to_slow", {{"Ts", "0.25"}});
  d.add("UnitDelay", "slow_delay", {{"Ts", "0.25"}, {"x0", "-1"}});
  d.add("ZeroOrderHold", "offset", {{"Ts", "0.3"}, {"offset", "0.05"}});
  d.connect("t", "fast.u");
  d.connect("fast", "to_slow.u");
  d.connect("to_slow", "slow_delay.u");
  d.connect("t", "offset.u");
  d.log("fast", "fast");
  d.log("to_slow", "slow");
  d.log("slow_delay", "slow_delay");
  d.log("offset", "offset");
  auto model = compile(std::move(d));
  ASSERT_EQ(model->sample_rates().size(), 3u);
  SimulationResult r = simulate(*model, options(1.0, 0.05));
  ASSERT_FALSE(r.failure) << *r.failure;
  // Hits: 0.1 s: 11; 0.25 s: 0, .25, .5, .75, 1 (0, 0.5 and 1 shared with 0.1 s); 0.3 s
  // from 0.05: 0.05, 0.35, 0.65, 0.95. Distinct instants: 11 + 2 + 4 = 17.
  EXPECT_EQ(r.sample_hits, 17);
  std::vector<double> t = r.column("time"), fast = r.column("fast"), slow = r.column("slow"),
                      delay = r.column("slow_delay"), off = r.column("offset");
  auto held = [](double ti, double ts, double offset) { return offset + ts * std::floor((ti - offset) / ts + 1e-9); };
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(fast[i], held(t[i], 0.1, 0), 1e-12) << t[i];
    // The slow rate samples the fast hold at its own hits: at 0.25 that is 0.2.
    EXPECT_NEAR(slow[i], held(held(t[i], 0.25, 0), 0.1, 0), 1e-12) << t[i];
    EXPECT_NEAR(delay[i], t[i] < 0.25 - 1e-9 ? -1.0 : held(held(t[i] - 0.25, 0.25, 0), 0.1, 0), 1e-12) << t[i];
    EXPECT_NEAR(off[i], t[i] < 0.05 - 1e-9 ? 0.0 : held(t[i], 0.3, 0.05), 1e-12) << t[i];
  }
}

// A held clock into an Integrator: x(t) is the integral of a staircase, piecewise
// linear. Every method is exact on it only if it stops at each hit.
TEST(Discrete, SolverStopsAtSampleHits) {
  for (const char* method : {"cvode-bdf", "cvode-adams", "rk4"}) {
    Diagram d("staircase");
    d.add("Clock", "t");
    d.add("ZeroOrderHold", "zoh", {{"Ts", "0.1"}});
    d.add("Integrator", "x");
    d.connect("t", "zoh.u");
    d.connect("zoh", "x.u");
    d.log("x", "x");
    auto model = compile(std::move(d));
    SimulationOptions o = options(0.35, 0.05);
    o.solver.method = parse_choice<SolverMethod>(method);
    SimulationResult r = simulate(*model, o);
    ASSERT_FALSE(r.failure) << *r.failure;
    EXPECT_EQ(r.stats.restarts, 3) << method;  // at 0.1, 0.2, 0.3
    // x(0.35) = 0.1*(0 + 0.1 + 0.2) + 0.05*0.3
    EXPECT_NEAR(r.column("x").back(), 0.045, 1e-12) << method;
  }
}

// x' = u, u[k] = -K x(t_k) held: x(t_{k+1}) = (1 - K Ts) x(t_k), a discrete P controller
// of a continuous plant through an explicit sampler.
TEST(Discrete, SampledControlOfAContinuousPlant) {
  Diagram d("sampled_loop");
  d.add("Integrator", "plant", {{"x0", "1"}});
  d.add("ZeroOrderHold", "adc", {{"Ts", "0.1"}});
  d.add("Gain", "ctrl", {{"K", "-4"}});
  d.connect("plant", "adc.u");
  d.connect("adc", "ctrl.u");
  d.connect("ctrl", "plant.u");
  d.log("plant", "x");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(1.0, 0.1));
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> x = r.column("x");
  for (size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(x[k], std::pow(0.6, static_cast<double>(k)), 1e-9) << k;
}

TEST(Discrete, RateTransitionsAreExplicit) {
  {  // a continuous signal straight into a UnitDelay
    Diagram d("no_sampler");
    d.add("Clock", "t");
    d.add("UnitDelay", "delay", {{"Ts", "0.1"}});
    d.connect("t", "delay.u");
    d.log("delay", "y");
    try {
      compile(std::move(d));
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("input 'delay.u' of the discrete block 'delay'"));
      EXPECT_THAT(e.what(), HasSubstr("comes from 't.y', which is continuous"));
      EXPECT_THAT(e.what(), HasSubstr("ZeroOrderHold or a RateTransition of sample time 0.1 s"));
    }
  }
  {  // another rate, through a Gain (which inherits its input's rate)
    Diagram d("two_rates");
    d.add("Clock", "t");
    d.add("ZeroOrderHold", "zoh", {{"Ts", "0.2"}});
    d.add("Gain", "g", {{"K", "2"}});
    d.add("UnitDelay", "delay", {{"Ts", "0.1"}});
    d.connect("t", "zoh.u");
    d.connect("zoh", "g.u");
    d.connect("g", "delay.u");
    d.log("delay", "y");
    EXPECT_THROW(
        {
          try {
            compile(std::move(d));
          } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("which is discrete with sample time 0.2 s"));
            throw;
          }
        },
        InputError);
  }
  {  // the same rate through a Sum with a Constant is fine
    Diagram d("same_rate");
    d.add("Clock", "t");
    d.add("ZeroOrderHold", "zoh", {{"Ts", "0.1"}});
    d.add("Constant", "c", {{"value", "1"}});
    d.add("Sum", "s", {{"signs", "+-"}});
    d.add("UnitDelay", "delay", {{"Ts", "0.1"}});
    d.connect("t", "zoh.u");
    d.connect("zoh", "s.in1");
    d.connect("c", "s.in2");
    d.connect("s", "delay.u");
    d.log("delay", "y");
    EXPECT_NO_THROW(compile(std::move(d)));
  }
}

}  // namespace
}  // namespace blocksim
