// The analytic Jacobian of the detailed actuator in the middle of a run, where its
// PneumaticLines read the valve flow's recorded past: the chain rule over the
// blocks' partials (analysis::model_jacobian, as `blocksim linearize` takes it; the
// lines' dmdot/dP = phi'(P) mdot_in(t - tau) among them) against central
// differences of the whole right-hand side at the same point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/analysis/linearizer.h"
#include "framework/jacobian/analytic_jacobian.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "framework/simulation/simulator.h"

namespace blocksim {
namespace detailed_actuator_jacobian_test {

// d(dx/dt)/dx at (t, x), dense row-major, by central differences; `noise` gets
// each entry's rounding error, 100 eps |dx_i/dt| / h_j (the truncation error is
// far below it at h_j = 1e-6 of the state's scale).
std::vector<double> detailed_actuator_differences(CompiledModel& m, double t, std::vector<double> x,
                                                  std::vector<double>& noise) {
  const int n = m.num_states();
  std::vector<double> dense(static_cast<size_t>(n) * n), up(n), down(n), base(n);
  noise.assign(dense.size(), 0.0);
  EXPECT_TRUE(m.compute_derivatives(t, x.data(), base.data()));
  for (int j = 0; j < n; ++j) {
    const double saved = x[j], h = 1e-6 * std::max(std::abs(saved), m.state_nominals()[j]);
    x[j] = saved + h;
    EXPECT_TRUE(m.compute_derivatives(t, x.data(), up.data()));
    x[j] = saved - h;
    EXPECT_TRUE(m.compute_derivatives(t, x.data(), down.data()));
    x[j] = saved;
    for (int i = 0; i < n; ++i) {
      dense[static_cast<size_t>(i) * n + j] = (up[i] - down[i]) / (2 * h);
      noise[static_cast<size_t>(i) * n + j] = 100 * 2.2e-16 * std::abs(base[i]) / h;
    }
  }
  return dense;
}

TEST(DetailedActuatorJacobian, MidRunTheAnalyticJacobianMatchesDifferencesThroughTheLines) {
  LoadedDiagram loaded =
      load_diagram(BLOCKSIM_SOURCE_DIR "/diagrams/variants/detailed_actuator/closed_loop_cascade.xml");
  auto m = compile(std::move(loaded.diagram));
  ASSERT_EQ(AnalyticJacobian::unavailable_reason(*m), "");
  SimulationOptions o = loaded.simulation;
  o.t_end = 0.3;
  Simulator sim(*m, o);
  sim.initialize();
  sim.advance_to(0.2);  // the valve open, the piston moving, both lines carrying flow
  ASSERT_NE(sim.history(), nullptr);
  ASSERT_GT(sim.history()->samples(), 0u);
  const double t = sim.time();
  const std::vector<double> x = sim.state();
  std::vector<double> noise;
  const std::vector<double> fd = detailed_actuator_differences(*m, t, x, noise);
  std::string method, reason;
  const Eigen::MatrixXd analytic = analysis::model_jacobian(*m, t, x, "analytic", method, reason);
  ASSERT_EQ(method, "analytic");
  const int n = m->num_states();
  const auto& names = m->state_names();
  int nonzeros = 0;
  // The lines' share of d(dP/dt)/dP is about 1e-7 of the chamber rows' largest
  // entry (d/dv): each entry is held to its own rounding error and 1e-9 of its row's
  // largest (a row whose terms cancel, as LuGre's dz/dt near its steady state, has
  // rounding errors of the terms, not of the sum).
  for (int i = 0; i < n; ++i) {
    double row_max = 0;
    for (int j = 0; j < n; ++j) row_max = std::max(row_max, std::abs(fd[static_cast<size_t>(i) * n + j]));
    for (int j = 0; j < n; ++j) {
      const size_t k = static_cast<size_t>(i) * n + j;
      nonzeros += analytic(i, j) != 0;
      EXPECT_NEAR(analytic(i, j), fd[k], 1e-6 * std::abs(fd[k]) + noise[k] + 1e-9 * row_max)
          << names[i] << " / " << names[j];
    }
  }
  EXPECT_GT(nonzeros, 2 * n);
}

}  // namespace
}  // namespace blocksim
