// The example diagrams with algebraic loops (diagrams/examples/algebraic_loop.xml and
// dae_rc_network.xml): they run on IDA and match their closed forms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/studies/runner.h"

namespace blocksim {
namespace example_loops_test {

const std::string kExamples = BLOCKSIM_SOURCE_DIR "/diagrams/examples/";

RunOutcome run(const std::string& diagram, std::vector<std::pair<std::string, std::string>> sets = {}) {
  RunRequest r;
  r.diagram = kExamples + diagram;
  r.load.overrides = std::move(sets);
  return run_diagram(r);
}

TEST(ExampleAlgebraicLoop, IsYEqualsUOverOnePlusA) {
  for (double a : {0.5, 4.0, -0.5}) {
    RunOutcome o = run("algebraic_loop.xml", {{"a", std::to_string(a)}});
    ASSERT_FALSE(o.result.failure) << *o.result.failure;
    EXPECT_EQ(o.result.solver, "ida");
    std::vector<double> t = o.result.column("time"), u = o.result.column("u"), y = o.result.column("y");
    ASSERT_EQ(t.size(), 401u);
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_DOUBLE_EQ(u[i], t[i] < 0.5 ? 0.0 : 1 + std::sin(M_PI * t[i])) << "t = " << t[i];
      EXPECT_NEAR(y[i], u[i] / (1 + a), 1e-10) << "a = " << a << ", t = " << t[i];
    }
  }
}

TEST(ExampleAlgebraicLoop, IsSingularAtAMinusOne) {
  // y = u + y: every y solves it while u = 0, none once u != 0. The loop's Jacobian is
  // singular either way, so the consistent initial condition already fails.
  RunOutcome o = run("algebraic_loop.xml", {{"a", "-1"}});
  ASSERT_TRUE(o.result.failure);
  EXPECT_EQ(o.result.failure_time, 0.0);
  EXPECT_THAT(*o.result.failure, ::testing::HasSubstr("IDACalcIC failed at t = 0"));
  EXPECT_THAT(*o.result.failure, ::testing::HasSubstr("algebraic loop through s.y, g.y"));
}

TEST(ExampleDaeRcNetwork, NodeSatisfiesKirchhoffAndStatesFollowTheirOdes) {
  RunOutcome o = run("dae_rc_network.xml");
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  EXPECT_EQ(o.result.solver, "ida");
  EXPECT_EQ(o.num_states, 2);
  EXPECT_LT(o.result.stats.steps, 2000);  // stiff: 1e-5 s against 1 s
  const double R1 = 1e3, R2 = 1e3, R3 = 1e3, R4 = 10, C2 = 1e-3;
  std::vector<double> t = o.result.column("time"), vs = o.result.column("Vs"), vn = o.result.column("vN"),
                      v1 = o.result.column("v1"), v2 = o.result.column("v2");
  const double g = 1 / R1 + 1 / R2 + 1 / R3 + 1 / R4;
  for (size_t i = 0; i < t.size(); ++i) {
    // The node: Kirchhoff's current law holds at every row, to rounding.
    EXPECT_NEAR(vn[i], (vs[i] / R1 + v2[i] / R2 + v1[i] / R4) / g, 1e-12) << "t = " << t[i];
    EXPECT_DOUBLE_EQ(vs[i], t[i] < 0.1 ? 0.0 : 1.0);
  }
  // After its 10 us transient the fast capacitor sits on the node (v1 = vN, no current
  // through R4), so vN = (Vs/R1 + v2/R2)/(1/R1 + 1/R2 + 1/R3) and the slow one is a
  // first-order lag, dv2/dt = (vN - v2)/(R2 C2) = b Vs - a v2. The reduction neglects
  // C1 dvN/dt, a relative error of about 1e-4 here.
  const double gq = 1 / R1 + 1 / R2 + 1 / R3;
  const double a = (1 - 1 / (R2 * gq)) / (R2 * C2);  // dv2/dt = -a v2 + b Vs
  const double b = 1 / (R1 * gq * R2 * C2);
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.11) continue;  // 1000 fast time constants after the step
    EXPECT_NEAR(v1[i], vn[i], 1e-5) << "t = " << t[i];
    const double v2_exact = b / a * (1 - std::exp(-a * (t[i] - 0.1)));
    EXPECT_NEAR(v2[i], v2_exact, 2e-4) << "t = " << t[i];
  }
}

}  // namespace
}  // namespace blocksim
