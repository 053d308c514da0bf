// The calibrated paper model (diagrams/calibrated_model.xml, tools/paper/calibrate_model.sh):
// it loads into every diagram reproduce-paper runs, it brings the cascade's step at
// 2.5 kg closer to the paper's Table 2 than MODEL.md's canonical parameters, and
// --model both prints the paper's published row above each pair.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "framework/studies/diagram_template.h"
#include "framework/studies/metrics.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::paper {
namespace calibrated_model_test {

using ::testing::HasSubstr;

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams";

Options calibrated() {
  Options o;
  o.diagram_dir = kDiagrams;
  use_calibrated_model(o);
  return o;
}

TEST(CalibratedModel, LoadsIntoEveryDiagramOfTheStudy) {
  const Options o = calibrated();
  ASSERT_FALSE(o.model_overrides.empty());
  for (const std::string d : {"closed_loop_cascade", "closed_loop_pid", "tracking_cascade", "tracking_pid",
                              "varying_frequency_cascade", "varying_frequency_pid", "open_loop_step", "open_loop_sine"}) {
    auto t = DiagramTemplate::load(kDiagrams + "/" + d + ".xml");
    Overrides overrides;
    for (const auto& m : o.model_overrides)
      if (d.rfind("open_loop", 0) != 0 || m.first.find('/') != std::string::npos) overrides.push_back(m);
    EXPECT_NO_THROW(t->instantiate(overrides)) << d;
  }
}

// Distance of a step response from the paper's row: overshoot in %, settling in s.
double distance(const metrics::StepMetrics& m, const PublishedStepRow& p, double record) {
  return std::abs(m.overshoot_percent - p.overshoot_percent) + std::abs(m.settling_time.value_or(record) - p.settling_time);
}

TEST(CalibratedModel, CascadeStepIsCloserToThePapersTableTwo) {
  auto cascade = DiagramTemplate::load(kDiagrams + "/closed_loop_cascade.xml");
  const PublishedStepRow& paper = published_table2().front();  // 2.5 kg, cascade
  ASSERT_EQ(paper.controller, "cascade");
  Overrides calibrated_overrides = calibrated().model_overrides;
  double d[2];
  int k = 0;
  for (const Overrides& overrides : {Overrides{}, calibrated_overrides}) {
    RunOutcome run = cascade->run(overrides);
    ASSERT_FALSE(run.result.failure);
    auto t = run.result.column("time"), x = run.result.column("x");
    d[k++] = distance(metrics::step_metrics(t, x, 0.35, x.front()), paper, t.back());
  }
  EXPECT_LT(d[1], 0.7 * d[0]) << "canonical " << d[0] << ", calibrated " << d[1];
}

TEST(CalibratedModel, BothModelsPrintBesideThePublishedRow) {
  Study canonical, fitted;
  metrics::StepMetrics m;
  m.rise_time = 0.25;
  m.overshoot_percent = 16;
  canonical.table2 = {{2.5, "cascade", m}};
  m.overshoot_percent = 9;
  fitted.table2 = {{2.5, "cascade", m}};
  canonical.table3 = fitted.table3 = {{2.5, 0.5, 5.0, 12.0}};
  std::ostringstream out;
  print_comparison(out, {{"canonical", &canonical}, {"calibrated", &fitted}}, true);
  EXPECT_THAT(out.str(), HasSubstr("  2.5      cascade     published           0.280              1.270           7.80     0.029\n"
                                   "  2.5      cascade     canonical           0.250        not settled          16.00     0.000\n"
                                   "  2.5      cascade     calibrated          0.250        not settled           9.00     0.000\n"));
}

}  // namespace
}  // namespace blocksim::paper
