// The shipped tuned gains (diagrams/tuned_gains_{cascade,pid}.xml, written by
// tools/paper/tune_paper_gains.sh; docs/paper.md "With tuned gains"): evaluated on the
// paper's objective, as the script defines it, they
// - reproduce the objective value the file records (so a change to the model or the
//   solver that moves it shows up here, and the files get re-tuned), and
// - beat Table 1's gains by a wide margin, for the cascade and the classical PID.
#include <gtest/gtest.h>

#include <string>

#include "framework/studies/objective.h"
#include "framework/io/parameter_file.h"

namespace blocksim {
namespace tuned_gains_test {

const std::string kDiagrams = BLOCKSIM_SOURCE_DIR "/diagrams/";

// Sum over ML = 2.5, 5, 8 kg of ITAE of the E2 step error over 10 s plus
// 10 * RMSE of the E3 0.5 Hz tracking error.
ExperimentObjective paper_objective(const std::string& controller) {
  auto step = DiagramTemplate::load(kDiagrams + "closed_loop_" + controller + ".xml");
  auto tracking = DiagramTemplate::load(kDiagrams + "tracking_" + controller + ".xml");
  std::vector<Experiment> experiments;
  for (const char* ml : {"2.5", "5", "8"}) {
    Experiment x;
    x.label = std::string("step ML=") + ml;
    x.diagram = step;
    x.overrides = {{"ML", ml}};
    x.simulation.t_end = 10.0;
    x.objective.kind = ObjectiveKind::Itae;
    experiments.push_back(x);
    x.label = std::string("tracking ML=") + ml;
    x.diagram = tracking;
    x.overrides = {{"ML", ml}, {"f", "0.5"}};
    x.objective.kind = ObjectiveKind::Rmse;
    x.weight = 10.0;
    experiments.push_back(x);
  }
  return ExperimentObjective(std::move(experiments), {"Kp", "Ki", "Kd"}, Combine::Sum, 2);
}

class TunedGainsFile : public ::testing::TestWithParam<std::string> {};

TEST_P(TunedGainsFile, ReproducesItsRecordedObjectiveAndBeatsTableOne) {
  const std::string controller = GetParam();
  ParameterFile file = read_parameter_file(kDiagrams + "tuned_gains_" + controller + ".xml");
  std::vector<double> tuned(3);
  for (const auto& e : file.entries) {
    if (e.name == "Kp") tuned[0] = std::stod(e.value);
    if (e.name == "Ki") tuned[1] = std::stod(e.value);
    if (e.name == "Kd") tuned[2] = std::stod(e.value);
  }
  double recorded = 0, recorded_start = 0;
  for (const auto& [name, value] : file.tuning) {
    if (name == "value") recorded = std::stod(value);
    if (name == "start_value") recorded_start = std::stod(value);
  }
  ASSERT_GT(recorded, 0);
  ExperimentObjective objective = paper_objective(controller);
  Score paper = objective.evaluate({126.82, 99.24, 16.98});  // Table 1
  Score best = objective.evaluate(tuned);
  ASSERT_TRUE(paper.feasible);
  ASSERT_TRUE(best.feasible);
  // The tuner's own numbers, to within what a change of the last digits of a
  // trajectory can move a stick-slip response (the root brackets of CVODE's one-step
  // mode moved the cascade's Table 1 start by 1.1e-3 from the recorded value).
  EXPECT_NEAR(paper.total, recorded_start, 2e-3 * recorded_start);
  EXPECT_NEAR(best.total, recorded, 2e-3 * recorded);
  EXPECT_LT(best.total, 0.6 * paper.total);
}

INSTANTIATE_TEST_SUITE_P(BothControllers, TunedGainsFile, ::testing::Values("cascade", "pid"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace blocksim
