// Physical invariants of the hand-coded baseline actuator: each one ties several
// equations of MODEL.md together, so a wrong sign or area would break it.
#include "tools/bench/baseline_actuator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace blocksim::bench {
namespace baseline_test {

using ::testing::HasSubstr;

const ActuatorParams kP;
const double kAA = std::numbers::pi * kP.d * kP.d / 4.0;
const double kAr = std::numbers::pi * kP.drod * kP.drod / 4.0;
const double kAB = kAA - kAr;

double volume_a(double x) { return kAA * x + kP.V0A; }
double volume_b(double x) { return kAB * (kP.L - x) + kP.V0B; }
// Net pneumatic force on the piston, MODEL.md 1.4.
double pneumatic_force(const BaselineResult& r, std::size_t i) {
  return r.PA[i] * kAA - r.PB[i] * kAB - kP.Pa * kAr;
}
std::size_t index_at(const BaselineResult& r, double t) {
  return static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), t - 1e-12) - r.t.begin());
}

// E1a is cheap (a few ms); run it once for the suite.
const BaselineResult& e1a() {
  static const BaselineResult r = run_baseline(e1a_config());
  return r;
}

TEST(BaselineOrifice, ConstantsComeFromKAndRAndMatchModelMd) {
  // MODEL.md 1.1: choked flow Cf Av C1 Pu / sqrt(T) with C1 = 0.040418.
  const double av = 1e-6;
  EXPECT_NEAR(orifice_mass_flow(5e5, 1e5, av, kP) / (kP.Cf * av * 5e5 / std::sqrt(kP.T)), 0.040418,
              1e-6);
  // Subsonic at r = 0.9: C2 = 0.156174.
  const double r = 0.9;
  const double shape = std::pow(r, 1 / 1.4) * std::sqrt(1 - std::pow(r, 0.4 / 1.4));
  EXPECT_NEAR(orifice_mass_flow(5e5, 4.5e5, av, kP) / (kP.Cf * av * 5e5 / std::sqrt(kP.T) * shape),
              0.156174, 1e-6);
  EXPECT_NEAR(valve_area(10.0, kP), 7.83e-6, 0.01e-6);  // MODEL.md 1.2: Av(10 V)
  EXPECT_EQ(valve_area(-3.0, kP), valve_area(3.0, kP));
}

TEST(BaselineOrifice, SignedContinuousAndMonotone) {
  const double av = 5e-7;
  const double pu = 4e5;
  EXPECT_EQ(orifice_mass_flow(pu, pu, av, kP), 0.0);
  EXPECT_EQ(orifice_mass_flow(pu, 1e5, 0.0, kP), 0.0);
  const double pcr = std::pow(2.0 / 2.4, 1.4 / 0.4);
  // Continuous at the choked limit and at the laminar band edge.
  EXPECT_NEAR(orifice_mass_flow(pu, pu * pcr * (1 - 1e-9), av, kP),
              orifice_mass_flow(pu, pu * pcr * (1 + 1e-9), av, kP), 1e-9 * 1e-3);
  EXPECT_NEAR(orifice_mass_flow(pu, pu * 0.999 * (1 - 1e-12), av, kP),
              orifice_mass_flow(pu, pu * 0.999 * (1 + 1e-12), av, kP), 1e-12);
  double previous = std::numeric_limits<double>::infinity();
  for (double pd = 0.5e5; pd <= 6e5; pd += 1e3) {
    const double m = orifice_mass_flow(pu, pd, av, kP);
    EXPECT_EQ(m, -orifice_mass_flow(pd, pu, av, kP)) << pd;  // flow goes downhill, both ways
    EXPECT_LE(m, previous) << pd;
    previous = m;
  }
}

TEST(BaselineActuator, NothingMovesWithTheValveClosedAtAmbient) {
  BaselineConfig c = e1a_config();
  c.u_open = [](double) { return 0.0; };
  c.breakpoints.clear();
  c.t_end = 2.0;
  const BaselineResult r = run_baseline(c);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_NEAR(r.x[i], 0.25, 1e-12) << r.t[i];
    ASSERT_NEAR(r.v[i], 0.0, 1e-12) << r.t[i];
    // Not bit-exact: AA - AB - Ar is a rounding error, not 0, so a force of ~1e-16 N
    // remains for friction to hold.
    ASSERT_NEAR(r.PA[i], kP.Pa, 1e-6) << r.t[i];
    ASSERT_NEAR(r.PB[i], kP.Pa, 1e-6) << r.t[i];
  }
}

TEST(BaselineActuator, ClosedChambersAreIsentropicAndFrictionHoldsTheRest) {
  // Valve closed, A charged: the piston extends against the gas spring in B. With no
  // flow, MODEL.md 1.3 integrates to P V^k = const in each chamber (adiabatic).
  BaselineConfig c = e1a_config();
  c.u_open = [](double) { return 0.0; };
  c.breakpoints.clear();
  c.initial.PA = 3e5;
  c.t_end = 5.0;
  const BaselineResult r = run_baseline(c);
  const double ia = r.PA[0] * std::pow(volume_a(r.x[0]), kP.k);
  const double ib = r.PB[0] * std::pow(volume_b(r.x[0]), kP.k);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_NEAR(r.PA[i] * std::pow(volume_a(r.x[i]), kP.k) / ia, 1.0, 1e-4) << r.t[i];
    ASSERT_NEAR(r.PB[i] * std::pow(volume_b(r.x[i]), kP.k) / ib, 1.0, 1e-4) << r.t[i];
  }
  EXPECT_GT(*std::max_element(r.x.begin(), r.x.end()), 0.35);  // it did move, and far
  // At rest, stiction (at most Fs) balances what is left of the pneumatic force.
  const std::size_t end = r.t.size() - 1;
  EXPECT_NEAR(r.v[end], 0.0, 1e-6);
  EXPECT_GT(std::abs(pneumatic_force(r, end)), 0.1);
  EXPECT_LE(std::abs(pneumatic_force(r, end)), kP.Fs);
  EXPECT_NEAR(r.Ff[end], pneumatic_force(r, end), 1e-3);
}

TEST(BaselineActuator, E1aSamplesTheInterpolatedSolutionOnTheOutputGrid) {
  const BaselineResult& r = e1a();
  ASSERT_EQ(r.t.size(), 4001u);
  for (std::size_t k = 0; k < r.t.size(); ++k) ASSERT_DOUBLE_EQ(r.t[k], 1e-3 * static_cast<double>(k));
  EXPECT_EQ(r.t.back(), 4.0);
  EXPECT_GT(r.steps, 100);
  EXPECT_GT(r.rhs_evals, r.steps);
  EXPECT_GT(r.jac_evals, 0);
  EXPECT_GT(r.solve_seconds, 0.0);
}

TEST(BaselineActuator, E1aNothingHappensBeforeTheEdge) {
  // The step at 0.1 s must not leak into the segment before it: the stop time and
  // the one-sided input evaluation keep u = 0 up to and including the last step.
  const BaselineResult& r = e1a();
  const std::size_t edge = index_at(r, 0.1);
  for (std::size_t i = 0; i <= edge; ++i) {
    ASSERT_EQ(r.x[i], 0.25) << r.t[i];
    ASSERT_EQ(r.PA[i], kP.Pa) << r.t[i];
    ASSERT_EQ(r.PB[i], kP.Pa) << r.t[i];
  }
  EXPECT_EQ(r.u[edge - 1], 0.0);
  EXPECT_EQ(r.u[edge], 2.0);  // right-continuous input at the edge itself
  EXPECT_GT(r.PA[edge + 1], kP.Pa);
}

TEST(BaselineActuator, E1aExtendsToTheStopFillsAThenRetracts) {
  const BaselineResult& r = e1a();
  const std::size_t i_edge2 = index_at(r, 2.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_GE(r.x[i], -1e-3) << r.t[i];
    ASSERT_LE(r.x[i], kP.L + 1e-3) << r.t[i];
    ASSERT_LE(r.PA[i], kP.Ps * (1 + 1e-6)) << r.t[i];  // nothing pumps above supply
    ASSERT_GE(r.PB[i], kP.Pa * (1 - 1e-6)) << r.t[i];  // B only ever exhausts to ambient
    ASSERT_LE(std::abs(r.z[i]), kP.Fs / kP.sigma0 * (1 + 1e-6)) << r.t[i];  // LuGre bound
    if (i > 0 && i < i_edge2) {
      ASSERT_GE(r.mA[i], 0.0) << r.t[i];  // u > 0: supply -> A, B -> exhaust
      ASSERT_LE(r.mB[i], 0.0) << r.t[i];
    }
  }
  EXPECT_GT(r.x[index_at(r, 0.3)], 0.26);
  // By 2.0 s the piston rests on the end stop and A has filled to supply pressure.
  EXPECT_NEAR(r.x[i_edge2], kP.L, 1e-4);
  EXPECT_NEAR(r.PA[i_edge2], kP.Ps, 1e-3 * kP.Ps);
  EXPECT_NEAR(r.PB[i_edge2], kP.Pa, 1e-3 * kP.Pa);
  // Static balance on the stop: pneumatic force = stop spring + friction hold.
  EXPECT_NEAR(pneumatic_force(r, i_edge2) - r.Ff[i_edge2], kP.kstop * (r.x[i_edge2] - kP.L),
              1e-3 * pneumatic_force(r, i_edge2));
  // -2 V: retraction at a steady speed.
  EXPECT_LT(r.x.back(), r.x[i_edge2] - 0.3);
  EXPECT_LT(r.v.back(), -0.1);
}

TEST(BaselineActuator, E1aChamberAEnergyBalanceMatchesTheLoggedFlow) {
  // MODEL.md 1.3 is d(P V)/dt = k R T mA - (k - 1) P dV/dt: integrating the logged
  // mA, PA, v must give the logged change of PA VA (trapezoid on the 1 ms grid).
  const BaselineResult& r = e1a();
  const auto rate = [&](std::size_t i) {
    return kP.k * kP.R * kP.T * r.mA[i] - (kP.k - 1.0) * r.PA[i] * kAA * r.v[i];
  };
  double integral = 0.0;
  double worst = 0.0;
  double scale = 0.0;
  const double pv0 = r.PA[0] * volume_a(r.x[0]);
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    integral += 0.5 * (rate(i - 1) + rate(i)) * (r.t[i] - r.t[i - 1]);
    const double change = r.PA[i] * volume_a(r.x[i]) - pv0;
    worst = std::max(worst, std::abs(change - integral));
    scale = std::max(scale, std::abs(change));
  }
  EXPECT_GT(scale, 10.0);  // [J]: the balance is not trivially zero
  EXPECT_LT(worst, 2e-3 * scale);
}

TEST(BaselineActuator, E1aIsConvergedInTheTolerance) {
  BaselineConfig tight = e1a_config();
  tight.rtol = 1e-9;
  const BaselineResult fine = run_baseline(tight);
  const BaselineResult& r = e1a();
  ASSERT_EQ(fine.t.size(), r.t.size());
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_NEAR(r.x[i], fine.x[i], 1e-5) << r.t[i];
    ASSERT_NEAR(r.PA[i], fine.PA[i], 10.0) << r.t[i];
  }
  EXPECT_GT(fine.steps, r.steps);
}

TEST(BaselineActuator, CascadeTracksTheStepUntilFrictionHoldsIt) {
  const BaselineResult r = run_baseline(step_config(BaselineMode::kClosedLoopCascade, 2.5));
  ASSERT_EQ(r.t.back(), 10.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_LE(std::abs(r.u[i]), kP.umax) << r.t[i];
    ASSERT_LE(std::abs(r.z[i]), kP.Fs / kP.sigma0 * (1 + 1e-6)) << r.t[i];
    if (r.t[i] >= 3.0) {
      ASSERT_LT(std::abs(r.x[i] - 0.35), 3e-3) << r.t[i];
    }
  }
  EXPECT_EQ(r.u.front(), kP.umax);  // the 0.1 m error saturates at once; D(0) = 0
  // Integral action against stiction gives a slow stick-slip hunt: within the 2 %
  // band (2 mm) at the end, but not at 1 mm with the Table 1 gains.
  EXPECT_LT(std::abs(r.x.back() - 0.35), 2e-3);
  EXPECT_NEAR(r.v.back(), 0.0, 1e-4);
}

TEST(BaselineActuator, PidWithTableOneGainsStaysBoundedAndSaturated) {
  // Without the inner velocity loop the lightly damped pneumatic spring is not
  // stabilised: a limit cycle of a few cm with the voltage hitting the clamp.
  const BaselineResult r = run_baseline(step_config(BaselineMode::kClosedLoopPid, 2.5));
  ASSERT_EQ(r.t.back(), 15.0);
  double umax_seen = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    ASSERT_LE(std::abs(r.u[i]), kP.umax) << r.t[i];
    ASSERT_GE(r.x[i], 0.25 - 1e-9) << r.t[i];
    ASSERT_LE(r.x[i], 0.45) << r.t[i];
    if (r.t[i] > 5.0) umax_seen = std::max(umax_seen, std::abs(r.u[i]));
  }
  EXPECT_EQ(umax_seen, kP.umax);
}

TEST(BaselineErrors, BadConfigIsRejected) {
  BaselineConfig c = e1a_config();
  c.output_interval = 0.0;
  EXPECT_THROW(run_baseline(c), std::invalid_argument);
  c = e1a_config();
  c.ML = -1.0;
  EXPECT_THROW(run_baseline(c), std::invalid_argument);
  c = step_config(BaselineMode::kClosedLoopCascade);
  c.dx_ref = nullptr;
  EXPECT_THROW(run_baseline(c), std::invalid_argument);
}

TEST(BaselineErrors, ExceptionsFromTheInputReachTheCaller) {
  BaselineConfig c = e1a_config();
  c.u_open = [](double t) -> double {
    if (t > 0.5) throw std::domain_error("input table ends at 0.5 s");
    return 1.0;
  };
  EXPECT_THROW(run_baseline(c), std::domain_error);
}

TEST(BaselineErrors, SolverFailureNamesTheCallAndTime) {
  BaselineConfig c = e1a_config();
  c.u_open = [](double t) { return t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0; };
  c.breakpoints.clear();
  try {
    (void)run_baseline(c);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("baseline: CVode failed with CV_"));
    EXPECT_THAT(e.what(), HasSubstr("at t = "));
    EXPECT_THAT(e.what(), HasSubstr("non-finite control voltage u at t = 0.5"));
  }
}

}  // namespace
}  // namespace blocksim::bench
