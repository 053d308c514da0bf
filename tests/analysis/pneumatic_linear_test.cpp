// The linearisation of the pneumatic actuator (MODEL.md): its pneumatic-spring
// natural frequency at mid-stroke, and the analytic A and B of the cascade loop
// against central differences of the nonlinear model itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/analysis/linear_model.h"
#include "framework/analysis/linearizer.h"
#include "framework/analysis/operating_point.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"

namespace blocksim::analysis {
namespace pneumatic_linear_test {

const std::string kDiagrams = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/";

// With the valve closed (u = 0 at t = 0), friction off and PA = PB = Pa, the piston
// rides on two adiabatic air springs. Linearising MODEL.md 1.3-1.4 at v = 0:
//   d(dPA)/dv = -k PA AA/VA, d(dPB)/dv = k PB AB/VB, (ML+Mp) dv/dt = AA dPA - AB dPB
// gives dv/dt'' = -(k/(ML+Mp)) (PA AA^2/VA + PB AB^2/VB) v: the textbook
//   w_n = sqrt(k (PA AA^2/VA + PB AB^2/VB) / (ML + Mp)),
// with VA = AA x + V0A, VB = AB (L - x) + V0B. For x = 0.25 m, ML = 2.5 kg this is
// about 7.8 rad/s. (sigma0 must be positive: 1e-6 N/m adds 1e-8 relative.)
TEST(PneumaticLinear, MidStrokeNaturalFrequencyIsThePneumaticSpring) {
  for (double ml : {2.5, 5.0, 8.0}) {
    LoadOptions load;
    load.overrides = {{"plant/sigma0", "1e-6"}, {"plant/sigma1", "0"}, {"plant/B", "0"},
                      {"plant/ML", std::to_string(ml)}};
    LoadedDiagram loaded = load_diagram(kDiagrams + "open_loop_step.xml", load);
    const LinearModel lin = linearize(std::move(loaded.diagram), {0, {}}, {{{"u"}, {"x"}, {}}, "auto"});
    EXPECT_EQ(lin.method, "analytic");
    const double k = 1.4, Pa = 1e5, d = 0.015, drod = 0.006, L = 0.5, V0 = 5e-6, Mp = 0.15, x = 0.25;
    const double AA = std::numbers::pi * d * d / 4, AB = AA - std::numbers::pi * drod * drod / 4;
    const double VA = AA * x + V0, VB = AB * (L - x) + V0;
    const double wn = std::sqrt(k * (Pa * AA * AA / VA + Pa * AB * AB / VB) / (ml + Mp));
    double highest = 0;
    for (auto p : poles(lin)) {
      EXPECT_LT(std::abs(p.real()), 1e-6 * wn) << "undamped: no pole off the imaginary axis";
      highest = std::max(highest, std::abs(p.imag()));
    }
    EXPECT_NEAR(highest, wn, 1e-6 * wn) << "ML = " << ml;
    // The zero-lapped valve's area grows as u^2: no first-order effect of u at u = 0.
    EXPECT_EQ(lin.B.norm(), 0.0);
  }
}

// A: the analytic Jacobian of the instrumented model against central differences
// of the plain compiled model; B: against differences of the reference parameter
// itself (the diagram loaded with x_final +- h), i.e. of the nonlinear model.
TEST(PneumaticLinear, CascadeAAndBMatchDifferencesOfTheNonlinearModel) {
  const std::string file = kDiagrams + "closed_loop_cascade.xml";
  LoadedDiagram for_snapshot = load_diagram(file);
  auto snapshot_model = compile(std::move(for_snapshot.diagram));
  const OperatingPoint op = snapshot(*snapshot_model, for_snapshot.simulation, 0.15);
  const LinearModel lin = linearize(std::move(load_diagram(file).diagram), op, {{{"x_ref"}, {"x"}, {}}, "analytic"});

  auto derivatives = [&](const std::string& x_final, const std::vector<double>& x) {
    LoadOptions load;
    load.overrides = {{"x_final", x_final}};
    auto model = compile(std::move(load_diagram(file, load).diagram));
    std::vector<double> dx(x.size());
    model->initial_states(op.time);
    EXPECT_TRUE(model->compute_derivatives(op.time, x.data(), dx.data()));
    return dx;
  };
  auto model = compile(std::move(load_diagram(file).diagram));
  std::vector<double> x = state_vector(*model, op);
  const int n = model->num_states();
  ASSERT_EQ(lin.A.rows(), n);
  for (int i = 0; i < n; ++i) EXPECT_EQ(lin.states[i].name, model->state_names()[i]);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(std::abs(x[j]), model->state_nominals()[j]);
    std::vector<double> up = x, down = x;
    up[j] += h;
    down[j] -= h;
    const auto fu = derivatives("0.35", up), fd = derivatives("0.35", down);
    for (int i = 0; i < n; ++i) {
      const double diff = (fu[i] - fd[i]) / (2 * h);
      EXPECT_NEAR(lin.A(i, j), diff, 1e-5 * std::max(1.0, std::abs(diff)))
          << model->state_names()[i] << " / " << model->state_names()[j];
    }
  }
  const double h = 1e-7;
  const auto fu = derivatives("0.35 + 1e-7", x), fd = derivatives("0.35 - 1e-7", x);
  for (int i = 0; i < n; ++i) {
    const double diff = (fu[i] - fd[i]) / (2 * h);
    EXPECT_NEAR(lin.B(i, 0), diff, 1e-5 * std::max(1.0, std::abs(diff))) << model->state_names()[i];
  }
  EXPECT_GT(lin.B.norm(), 0) << "the reference reaches the states at this point";
}

// A delay is a constant in a linearisation (docs/blocks.md, "History"; no Pade
// approximation): there is no recorded past, so a PneumaticLine reads its valve end
// as y0 and is the flow phi(P) y0. The valve flow has no effect (B's first column is
// 0, where e^(-s tau) would be 1 at s = 0); the chamber pressure enters through phi:
// d(mdot)/dP = phi Rt R T l / (2 c P^2) y0, computed here from the paper's formulas.
TEST(PneumaticLinear, ALineIsAConstantFlowInALinearisation) {
  Diagram d("line_linear");
  d.add("Constant", "valve", {{"value", "1e-3"}});
  d.add("Constant", "chamber", {{"value", "3e5"}});
  d.add("PneumaticLine", "line", {{"y0", "2e-3"}});
  d.add("Integrator", "mass");
  d.connect("valve", "line.mdot_in");
  d.connect("chamber", "line.P");
  d.connect("line", "mass.u");
  const LinearModel lin = linearize(std::move(d), {0, {}}, {{{"valve", "chamber"}, {"mass"}, {}}, "analytic"});
  ASSERT_EQ(lin.B.rows(), 1);
  ASSERT_EQ(lin.B.cols(), 2);
  EXPECT_EQ(lin.B(0, 0), 0.0) << "the valve flow reaches the chamber only through the delay's past";
  const double c = std::sqrt(1.4 * 287 * 293.15), P = 3e5;
  const double decay = 32 * 1.81e-5 / (4e-3 * 4e-3) * 287 * 293.15 * 0.5 / (2 * c);
  const double dmdot_dP = std::exp(-decay / P) * decay / (P * P) * 2e-3;  // 4.89e-11 kg/(s Pa)
  EXPECT_NEAR(lin.B(0, 1), dmdot_dP, 1e-9 * dmdot_dP);
  EXPECT_EQ(lin.constant_history_blocks, std::vector<std::string>{"line"}) << "the model says which blocks it held";
}

}  // namespace
}  // namespace blocksim::analysis
