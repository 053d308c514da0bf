// Every block that provides analytic partials agrees with a central difference of
// its own outputs and derivatives at random points (framework/testing/
// partials_check.h), in each of its modes; and the checker itself catches a wrong
// and a missing partial.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "framework/registry.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim {
namespace block_partials_test {

using testing::BlockHarness;
using testing::partials_mismatches;

using Rng = std::mt19937;
double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
std::vector<double> uniform_vec(Rng& rng, size_t n, double lo, double hi) {
  std::vector<double> v(n);
  for (double& x : v) x = uniform(rng, lo, hi);
  return v;
}
// Away from zero, either sign: for divisors and for |v|.
double nonzero(Rng& rng, double lo, double hi) { return (uniform(rng, 0, 1) < 0.5 ? -1 : 1) * uniform(rng, lo, hi); }

struct Case {
  std::string name;  // for messages
  std::string type;
  std::map<std::string, std::string> params;
  std::function<void(BlockHarness&, Rng&)> draw;  // random inputs and states
};

const double kPa = 1e5;

std::vector<Case> cases() {
  return {
      {"Gain", "Gain", {{"K", "2.5"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 3, -5, 5)); }},
      {"P", "P", {{"Kp", "-3"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform(r, -5, 5)); }},
      {"Sum", "Sum", {{"signs", "+-+"}},
       [](BlockHarness& h, Rng& r) {
         for (const char* in : {"in1", "in2", "in3"}) h.set_input(in, uniform_vec(r, 2, -5, 5));
       }},
      {"Product", "Product", {{"ops", "*/*"}},
       [](BlockHarness& h, Rng& r) {
         for (const char* in : {"in1", "in2", "in3"}) h.set_input(in, {nonzero(r, 0.2, 3), nonzero(r, 0.2, 3)});
       }},
      // Inside and beyond both limits: modes follow the input at each point.
      {"Saturation", "Saturation", {{"lower", "-1"}, {"upper", "2"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 4, -3, 4)); }},
      {"Integrator", "Integrator", {{"width", "2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform_vec(r, 2, -3, 3));
         h.states() = uniform_vec(r, 2, -3, 3);
       }},
      // States inside and beyond the limits, held there or leaving (not exactly on a
      // limit: the clamp has a kink there, and no derivative).
      {"Integrator (limited)", "Integrator", {{"lower", "-1"}, {"upper", "1"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", nonzero(r, 0.1, 3));
         h.states() = {uniform(r, -1.5, 1.5)};
       }},
      {"TransferFunction (strictly proper)", "TransferFunction", {{"num", "2, 1"}, {"den", "1, 3, 2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform(r, -2, 2));
         h.states() = uniform_vec(r, 2, -2, 2);
       }},
      {"TransferFunction (feedthrough)", "TransferFunction", {{"num", "4, 2, 3"}, {"den", "2, 3, 1"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform(r, -2, 2));
         h.states() = uniform_vec(r, 2, -2, 2);
       }},
      {"Abs", "Abs", {}, [](BlockHarness& h, Rng& r) { h.set_input("u", {nonzero(r, 0.1, 3), nonzero(r, 0.1, 3)}); }},
      {"Sign", "Sign", {}, [](BlockHarness& h, Rng& r) { h.set_input("u", {nonzero(r, 0.1, 3), nonzero(r, 0.1, 3)}); }},
      {"DeadZone", "DeadZone", {{"start", "-0.5"}, {"end", "1"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 3, -3, 3)); }},
      {"MinMax (min)", "MinMax", {{"function", "min"}, {"inputs", "3"}},
       [](BlockHarness& h, Rng& r) {
         for (const char* in : {"in1", "in2", "in3"}) h.set_input(in, uniform_vec(r, 2, -3, 3));
       }},
      {"MinMax (max)", "MinMax", {{"function", "max"}, {"inputs", "2"}},
       [](BlockHarness& h, Rng& r) {
         for (const char* in : {"in1", "in2"}) h.set_input(in, uniform_vec(r, 2, -3, 3));
       }},
      // Each side of the threshold, and the u2~=0 criterion (no mode; in2 = 0, where
      // in3 passes, is a jump no difference quotient can straddle).
      {"Switch", "Switch", {{"threshold", "0.5"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("in1", uniform_vec(r, 2, -3, 3));
         h.set_input("in2", uniform(r, 0, 1) < 0.5 ? uniform(r, -1, 0.4) : uniform(r, 0.6, 2));
         h.set_input("in3", uniform_vec(r, 2, -3, 3));
       }},
      {"Switch (u2~=0)", "Switch", {{"criterion", "u2~=0"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("in1", uniform_vec(r, 1, -3, 3));
         h.set_input("in2", nonzero(r, 0.1, 2));
         h.set_input("in3", uniform_vec(r, 1, -3, 3));
       }},
      {"Mux", "Mux", {{"inputs", "2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("in1", uniform_vec(r, 2, -2, 2));
         h.set_input("in2", uniform_vec(r, 1, -2, 2));
       }},
      {"Demux", "Demux", {{"outputs", "3"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 3, -2, 2)); }},
      // Unsaturated and saturated, each anti-windup.
      {"PID (back-calculation)", "PID",
       {{"Kp", "12"}, {"Ki", "9"}, {"Kd", "1.7"}, {"N", "100"}, {"Kb", "1.5"}, {"umin", "-10"}, {"umax", "10"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("e", uniform(r, -1, 1));
         h.states() = {uniform(r, -8, 8), uniform(r, -2, 2)};
       }},
      {"PID (clamping)", "PID",
       {{"Kp", "12"}, {"Ki", "9"}, {"Kd", "1.7"}, {"umin", "-10"}, {"umax", "10"}, {"anti_windup", "clamping"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("e", uniform(r, -1, 1));
         h.states() = {uniform(r, -8, 8), uniform(r, -2, 2)};
       }},
      {"PID (none, no feedthrough)", "PID", {{"Kp", "0"}, {"Ki", "9"}, {"Kd", "0"}, {"anti_windup", "none"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("e", uniform(r, -1, 1));
         h.states() = {uniform(r, -8, 8), uniform(r, -2, 2)};
       }},
      // Choked, subsonic and laminar, either direction.
      {"Orifice", "Orifice", {},
       [](BlockHarness& h, Rng& r) {
         const double pu = uniform(r, 1, 6) * kPa;
         const double ratio = std::vector<double>{uniform(r, 0.1, 0.5), uniform(r, 0.55, 0.99), uniform(r, 0.9992, 0.9999)}
             [static_cast<size_t>(uniform(r, 0, 2.999))];
         const bool forward = uniform(r, 0, 1) < 0.5;
         h.set_input("p1", forward ? pu : pu * ratio);
         h.set_input("p2", forward ? pu * ratio : pu);
         h.set_input("area", uniform(r, 1e-7, 8e-6));
       }},
      // Both directions, within and beyond the saturation.
      {"Valve4Way", "Valve4Way", {}, [](BlockHarness& h, Rng& r) { h.set_input("u", nonzero(r, 0.05, 12)); }},
      {"Chamber A", "Chamber", {{"side", "A"}, {"area", "1.767e-4"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("mdot", uniform(r, -1e-3, 1e-3));
         h.set_input("x", uniform(r, 0.01, 0.49));
         h.set_input("v", uniform(r, -0.5, 0.5));
         h.states() = {uniform(r, 1, 6) * kPa};
       }},
      {"Chamber B", "Chamber", {{"side", "B"}, {"area", "1.484e-4"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("mdot", uniform(r, -1e-3, 1e-3));
         h.set_input("x", uniform(r, 0.01, 0.49));
         h.set_input("v", uniform(r, -0.5, 0.5));
         h.states() = {uniform(r, 1, 6) * kPa};
       }},
      // Free, on either stop pushing, and on a stop that would pull (released).
      {"Piston", "Piston", {},
       [](BlockHarness& h, Rng& r) {
         h.set_input("PA", uniform(r, 1, 6) * kPa);
         h.set_input("PB", uniform(r, 1, 6) * kPa);
         h.set_input("Ff", uniform(r, -10, 10));
         h.set_input("FL", uniform(r, -10, 10));
         const double where = uniform(r, 0, 1);
         const double x = where < 0.3 ? uniform(r, -2e-3, -1e-4) : where < 0.6 ? uniform(r, 0.5001, 0.502) : uniform(r, 0.01, 0.49);
         h.states() = {x, uniform(r, -0.5, 0.5)};
       }},
      {"LuGreFriction", "LuGreFriction", {},
       [](BlockHarness& h, Rng& r) {
         h.set_input("v", nonzero(r, 1e-4, 0.5));
         h.states() = {uniform(r, -6e-5, 6e-5)};
       }},
      // Issue 19's blocks: tables, functions, linear systems, nonlinearities.
      {"Lookup1D (linear)", "Lookup1D", {{"breakpoints", "0, 1, 3"}, {"table", "1, -2, 4"}, {"extrapolation", "extrapolate"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform(r, -1, 4)); }},
      {"Lookup1D (spline)", "Lookup1D", {{"breakpoints", "0, 1, 3, 4"}, {"table", "1, -2, 4, 0"}, {"method", "spline"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform(r, -1, 5)); }},
      {"Lookup2D (linear)", "Lookup2D", {{"breakpoints1", "0, 1, 2"}, {"breakpoints2", "0, 2"}, {"table", "1, 2, 0, 5, 3, -1"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", uniform(r, -0.5, 2.5));
         h.set_input("u2", uniform(r, -0.5, 2.5));
       }},
      {"Lookup2D (spline)", "Lookup2D",
       {{"breakpoints1", "0, 1, 2"}, {"breakpoints2", "0, 1, 2"}, {"table", "1, 2, 0, 5, 3, -1, 2, 2, 4"}, {"method", "spline"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", uniform(r, 0, 2));
         h.set_input("u2", uniform(r, 0, 2));
       }},
      {"Polynomial", "Polynomial", {{"coefficients", "0.5, -1, 2, 3"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, -3, 3)); }},
      {"Bias", "Bias", {{"bias", "2"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, -3, 3)); }},
      {"DotProduct", "DotProduct", {},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", uniform_vec(r, 3, -3, 3));
         h.set_input("u2", uniform_vec(r, 3, -3, 3));
       }},
      {"MatrixGain", "MatrixGain", {{"K", "[1 0 2; 0 -3 4]"}, {"rows", "2"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 3, -3, 3)); }},
      {"Selector", "Selector", {{"indices", "2, 1, 2"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, -3, 3)); }},
      {"MathFunction (log)", "MathFunction", {{"function", "log"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, 0.1, 5)); }},
      {"MathFunction (pow)", "MathFunction", {{"function", "pow"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", uniform_vec(r, 2, 0.1, 3));
         h.set_input("u2", uniform_vec(r, 2, -2, 2));
       }},
      {"MathFunction (mod)", "MathFunction", {{"function", "mod"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", uniform_vec(r, 2, -5, 5));
         h.set_input("u2", nonzero(r, 0.5, 2));
       }},
      {"Trigonometric (atan2)", "Trigonometric", {{"function", "atan2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u1", {nonzero(r, 0.1, 3)});
         h.set_input("u2", {nonzero(r, 0.1, 3)});
       }},
      {"StateSpace", "StateSpace", {{"A", "[0 1 0; 0 0 1; -1 -2 -3]"}, {"B", "[0 0; 1 0; 0 1]"}, {"C", "[1 0 0]"}, {"D", "[0 2]"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform_vec(r, 2, -2, 2));
         h.states() = uniform_vec(r, 3, -2, 2);
       }},
      {"ZeroPole", "ZeroPole", {{"zeros", "-3"}, {"poles", "-1, -1"}, {"poles_imag", "2, -2"}, {"K", "2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform(r, -2, 2));
         h.states() = uniform_vec(r, 2, -2, 2);
       }},
      {"SecondOrderIntegrator", "SecondOrderIntegrator", {{"lower", "-1"}, {"upper", "1"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", nonzero(r, 0.1, 3));
         h.states() = {uniform(r, -0.9, 0.9), uniform(r, -2, 2)};
       }},
      {"Quantizer", "Quantizer", {{"q", "0.3"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, -3, 3)); }},
      // Outside a run the history blocks read their initial output: no present input matters.
      {"TransportDelay", "TransportDelay", {{"delay", "0.3"}, {"y0", "2"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform_vec(r, 2, -3, 3)); }},
      {"VariableTransportDelay", "VariableTransportDelay", {{"max_delay", "2"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform(r, -3, 3));
         h.set_input("tau", uniform(r, -1, 3));
       }},
      {"Memory", "Memory", {{"x0", "-1"}}, [](BlockHarness& h, Rng& r) { h.set_input("u", uniform(r, -3, 3)); }},
      {"Backlash", "Backlash", {{"width", "0.6"}, {"y0", "0.1"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", uniform(r, -3, 3)); }},
      {"CoulombViscousFriction", "CoulombViscousFriction", {{"Fc", "2"}, {"Fv", "0.7"}},
       [](BlockHarness& h, Rng& r) { h.set_input("u", {nonzero(r, 0.1, 3), nonzero(r, 0.1, 3)}); }},
      {"ProportionalValve", "ProportionalValve", {},
       [](BlockHarness& h, Rng& r) {
         h.set_input("u", uniform(r, -12, 12));
         h.states() = {uniform(r, -3e-3, 3e-3), uniform(r, -2, 2)};
       }},
      {"ValvePaths", "ValvePaths", {}, [](BlockHarness& h, Rng& r) { h.set_input("A", nonzero(r, 1e-7, 8e-6)); }},
      {"ChamberLeakage", "ChamberLeakage", {},
       [](BlockHarness& h, Rng& r) {
         h.set_input("PA", uniform(r, 1, 6) * kPa);
         h.set_input("PB", uniform(r, 1, 6) * kPa);
       }},
      // No recorded past here: the valve end reads y0, so dmdot/dP = phi'(P) y0.
      {"PneumaticLine", "PneumaticLine", {{"y0", "3e-3"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("mdot_in", uniform(r, -5e-3, 5e-3));
         h.set_input("P", uniform(r, 1, 6) * kPa);
       }},
      {"PID (setpoint, feed-forward, tracking)", "PID",
       {{"Kp", "2"}, {"Ki", "3"}, {"Kd", "0.5"}, {"N", "10"}, {"umin", "-1"}, {"umax", "4"}, {"structure", "setpoint"},
        {"b", "0.7"}, {"c", "0.2"}, {"feedforward", "true"}, {"tracking", "true"}, {"Kt", "3"}},
       [](BlockHarness& h, Rng& r) {
         h.set_input("r", uniform(r, -2, 2));
         h.set_input("y", uniform(r, -2, 2));
         h.set_input("uff", uniform(r, -2, 2));
         h.set_input("track", uniform(r, -2, 2));
         h.states() = uniform_vec(r, 2, -2, 2);
       }},
  };
}

TEST(BlockPartials, AgreeWithCentralDifferencesAtRandomPoints) {
  Rng rng(20261214);
  for (const Case& c : cases()) {
    BlockHarness h(c.type, c.params);
    ASSERT_TRUE(h.block().provides_partials()) << c.name;
    for (int k = 0; k < 40; ++k) {
      c.draw(h, rng);
      const std::vector<std::string> bad = partials_mismatches(h, 0.3);
      EXPECT_TRUE(bad.empty()) << c.name << " at draw " << k << ":\n  " << ::testing::PrintToString(bad);
    }
  }
}

// Every registered type that declares partials has a case above.
TEST(BlockPartials, EveryBlockWithPartialsIsChecked) {
  std::set<std::string> covered;
  for (const Case& c : cases()) covered.insert(c.type);
  // Parameters without a default get a placeholder ("u" for texts, 1 otherwise), as
  // `blocksim blocks` does; a few need values that make sense together.
  std::map<std::string, std::map<std::string, std::string>> required{
      {"Chamber", {{"area", "1e-4"}}},
      {"FromFile", {{"file", "diagrams/examples/data/valve_test_bench.csv"}}},
      {"TransferFunction", {{"num", "1"}, {"den", "1, 1"}}},
      {"DiscreteTransferFunction", {{"num", "1"}, {"den", "1, -0.5"}, {"Ts", "0.1"}}}};
  int with_partials = 0;
  for (const BlockType* t : Registry::instance().all()) {
    std::unique_ptr<BlockHarness> h;
    try {
      std::map<std::string, std::string> given = required[t->name];
      for (const auto& spec : t->schema.specs())
        if (!spec.default_text && !given.count(spec.name)) given[spec.name] = spec.kind == ParamKind::Text ? "u" : "1";
      h = std::make_unique<BlockHarness>(t->name, given);
    } catch (const std::exception& e) {
      ADD_FAILURE() << t->name << " cannot be created with its defaults: " << e.what();
      continue;
    }
    if (!h->block().provides_partials()) continue;
    ++with_partials;
    EXPECT_TRUE(covered.count(t->name)) << t->name << " provides partials but has no case in this test";
  }
  EXPECT_GE(with_partials, 15);
}

// The checker is not a tautology: a Gain whose partial is off by 1 %, and one that
// forgets it, are both reported.
class WrongGain : public Block {
 public:
  explicit WrongGain(double factor) : factor_(factor) {
    u_ = declare_input("u", 1);
    y_ = declare_output("y", 1, Depends::on({u_}));
    declare_partials();
  }
  void outputs(const Context& c) const override { c.out(y_) = 3 * c.in(u_); }
  void partials(const Context&, const Partials& p) const override {
    if (factor_ != 0) p.dy_du(y_, u_) = 3 * factor_;
  }

 private:
  double factor_;
  InputPort u_;
  OutputPort y_;
};

TEST(BlockPartials, CheckerReportsWrongAndMissingPartials) {
  for (double factor : {1.01, 0.0}) {
    BlockHarness h(std::make_unique<WrongGain>(factor));
    h.set_input("u", 0.7);
    const std::vector<std::string> bad = partials_mismatches(h, 0);
    ASSERT_EQ(bad.size(), 1u) << factor;
    EXPECT_THAT(bad[0], ::testing::HasSubstr("d y[0] / d u[0]: analytic " + std::string(factor == 0 ? "0" : "3.03")));
  }
  BlockHarness right(std::make_unique<WrongGain>(1.0));
  right.set_input("u", 0.7);
  EXPECT_TRUE(partials_mismatches(right, 0).empty());
}

}  // namespace
}  // namespace blocksim
