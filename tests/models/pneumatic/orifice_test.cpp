#include "models/pneumatic/orifice.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/testing/block_harness.h"
#include "models/pneumatic/gas.h"

namespace blocksim::pneumatic {
namespace orifice_test {

// Canonical values (MODEL.md 2), and hand-computed references (Python, double precision).
constexpr double kAv = 7.83e-6;        // Av(10 V) [m^2]
constexpr double kPcr = 0.5282817877171742;
// Laminar conductance dm/d(Pu - Pd) = Cf*Av*C2/sqrt(T) * psi(0.999)/(1 - 0.999) [kg/(s Pa)].
constexpr double kLaminarG = 9.049390788495962e-07;

OrificeConstants canonical() { return orifice_constants(0.75, 293.15, 1.4, 287.0, 0.999); }

TEST(OrificeGas, ConstantsMatchTheModelTo6Digits) {
  const GasConstants g = gas_constants(1.4, 287.0);
  EXPECT_NEAR(g.C1, 0.040418, 5e-7);
  EXPECT_NEAR(g.C2, 0.156174, 5e-7);
  EXPECT_NEAR(g.Pcr, 0.528282, 5e-7);
}

TEST(Orifice, ChokedValueByHand) {
  // m = Cf*Av*C1*Pu/sqrt(T) = 0.75 * 7.83e-6 * 0.0404184 * 5e5 / sqrt(293.15)
  testing::BlockHarness h("Orifice");
  h.set_input("p1", 5e5);
  h.set_input("p2", 1e5);
  h.set_input("area", kAv);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("mdot"), 0.006931502941179202, 1e-12);
}

TEST(Orifice, ChokedFlowIgnoresTheDownstreamPressure) {
  // Every r <= Pcr = 0.52828 gives the same choked value, right up to the critical ratio.
  const OrificeConstants c = canonical();
  for (double pd : {0.0, 1e5, 2e5, 2.5e5, 2.6e5, 2.64e5})
    EXPECT_NEAR(orifice_mass_flow(5e5, pd, kAv, c), 0.006931502941179202, 1e-12) << pd;
  // Just above it the flow is subsonic, i.e. already smaller.
  EXPECT_LT(orifice_mass_flow(5e5, 2.7e5, kAv, c), 0.006931502941179202 - 1e-9);
}

TEST(Orifice, SubsonicValueByHand) {
  // r = 2/3: m = Cf*Av*C2*Pu/sqrt(T) * r^(1/1.4) * sqrt(1 - r^(0.4/1.4))
  EXPECT_NEAR(orifice_mass_flow(3e5, 2e5, kAv, canonical()), 0.003978451969074776, 1e-12);
}

TEST(Orifice, LaminarValueByHand) {
  // 50 Pa drop at 1 bar: r = 0.9995 > r_lam, m = G * 50 Pa.
  EXPECT_NEAR(orifice_mass_flow(1e5, 0.9995e5, kAv, canonical()), kLaminarG * 50.0, 1e-15);
}

TEST(Orifice, AntisymmetricAndFlowsFromHighToLow) {
  const OrificeConstants c = canonical();
  const std::vector<std::pair<double, double>> pairs = {
      {5e5, 1e5}, {3e5, 2e5}, {1e5, 0.9995e5}, {1.2e5, 1e5}, {5e5, 0.3e5}, {2e5, 1.999e5}};
  for (auto [a, b] : pairs) {
    const double forward = orifice_mass_flow(a, b, kAv, c);
    EXPECT_GT(forward, 0.0) << a << " -> " << b;
    EXPECT_EQ(orifice_mass_flow(b, a, kAv, c), -forward) << a << " -> " << b;
  }
}

TEST(Orifice, BlockIsSignedToo) {
  testing::BlockHarness h("Orifice");
  h.set_input("p1", 1e5);
  h.set_input("p2", 5e5);
  h.set_input("area", kAv);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("mdot"), -0.006931502941179202, 1e-12);
}

TEST(Orifice, ContinuousAtTheCriticalRatio) {
  const OrificeConstants c = canonical();
  const double pu = 5e5;
  const double below = orifice_mass_flow(pu, pu * kPcr * (1 - 1e-9), kAv, c);
  const double above = orifice_mass_flow(pu, pu * kPcr * (1 + 1e-9), kAv, c);
  EXPECT_LT(std::abs(above - below) / below, 1e-6);
  EXPECT_NEAR(below, 0.006931502941179202, 1e-12);  // still the choked value
}

TEST(Orifice, ContinuousAtTheLaminarRatio) {
  const OrificeConstants c = canonical();
  const double pu = 3e5;
  const double below = orifice_mass_flow(pu, pu * 0.999 * (1 - 1e-10), kAv, c);
  const double above = orifice_mass_flow(pu, pu * 0.999 * (1 + 1e-10), kAv, c);
  EXPECT_LT(std::abs(above - below) / below, 1e-6);
  // m at r_lam = G * (1 - 0.999) * Pu, G independent of Pu.
  EXPECT_NEAR(below, kLaminarG * 0.001 * pu, 1e-6 * below);
}

TEST(Orifice, FiniteSlopeAtZeroPressureDrop) {
  const OrificeConstants c = canonical();
  for (double p : {1e5, 3e5, 5e5}) {
    const double dp = 1.0;  // Pa, well inside the laminar band (r_lam leaves 0.001*p)
    // Central difference across Pd = Pu, and one-sided just below it.
    const double central = (orifice_mass_flow(p, p + dp, kAv, c) -
                            orifice_mass_flow(p, p - dp, kAv, c)) / (2 * dp);
    const double one_sided = (orifice_mass_flow(p, p - 2 * dp, kAv, c) -
                              orifice_mass_flow(p, p - 3 * dp, kAv, c)) / dp;
    ASSERT_TRUE(std::isfinite(central));
    EXPECT_NEAR(central, -kLaminarG, 1e-9 * kLaminarG) << p;
    // Cf*Av*C2*Pu/sqrt(T) * (1 - r) is linear in Pu - Pd: the same slope everywhere in the band.
    EXPECT_NEAR(one_sided, -kLaminarG, 1e-9 * kLaminarG) << p;
  }
}

TEST(Orifice, ZeroAreaOrEqualPressuresGiveZero) {
  const OrificeConstants c = canonical();
  EXPECT_EQ(orifice_mass_flow(5e5, 1e5, 0.0, c), 0.0);
  EXPECT_EQ(orifice_mass_flow(5e5, 1e5, -1e-9, c), 0.0);
  EXPECT_EQ(orifice_mass_flow(3e5, 3e5, kAv, c), 0.0);
  testing::BlockHarness h("Orifice");
  h.set_input("p1", 5e5);
  h.set_input("p2", 1e5);
  h.set_input("area", 0.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("mdot"), 0.0);
}

TEST(Orifice, FeedsThroughAllInputs) {
  testing::BlockHarness h("Orifice");
  const Block& b = h.block();
  EXPECT_EQ(b.num_states(), 0);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(b.feeds_through(0, in));
}

TEST(Orifice, RejectsALaminarRatioOutsidePcrToOne) {
  try {
    testing::BlockHarness h("Orifice", {{"r_lam", "0.5"}});
    FAIL() << "r_lam = 0.5 < Pcr accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "r_lam");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("(Pcr, 1)"));
  }
  EXPECT_THROW(testing::BlockHarness("Orifice", {{"r_lam", "1"}}), ParamError);
  EXPECT_THROW(testing::BlockHarness("Orifice", {{"k", "1"}}), ParamError);
}

}  // namespace
}  // namespace blocksim::pneumatic
