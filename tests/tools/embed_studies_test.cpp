// The embedding API's studies (framework/embed/studies.h) against the commands: a
// sweep writes `blocksim sweep`'s CSV byte for byte, tuning finds `blocksim tune`'s
// optimum, and parameters() lists every scope with its docs.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "framework/embed/blocksim.h"
#include "tests/tools/cli_support.h"

namespace blocksim {
namespace embed_studies_test {

using cli_testing::slurp;

const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";

class EmbedStudies : public cli_testing::CliTest {};

TEST_F(EmbedStudies, SweepGivesTheRowsOfBlocksimSweep) {
  const Result cli = run({"sweep", kCascade, "--set", "Kv=12", "--grid", "ML=2.5,8", "--grid", "Kd=10,20",
                          "--metrics", "step", "--t-end", "1", "--jobs", "2", "--out", path("cli.csv").string(),
                          "--quiet"});
  ASSERT_EQ(cli.code, 0) << cli.err;
  auto sim = embed::Simulation::from_file(kCascade);
  sim.set("Kv", 12.0);
  sim.options().t_end = 1.0;
  SweepSpec spec;
  spec.grid = {{"ML", {"2.5", "8"}}, {"Kd", {"10", "20"}}};
  spec.metrics = "step";
  spec.jobs = 2;
  const embed::SweepTable table = sim.sweep(spec);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.columns.front(), "run");
  EXPECT_EQ(table.columns[1], "ML");
  write_sweep_csv(path("embed.csv").string(), table.spec, table.rows);
  EXPECT_EQ(slurp(path("embed.csv")), slurp(path("cli.csv")));
}

TEST_F(EmbedStudies, SweepRejectsWhatTheDiagramLacks) {
  auto sim = embed::Simulation::from_file(kCascade);
  SweepSpec spec;
  spec.grid = {{"MLL", {"1"}}};
  EXPECT_THROW(
      {
        try {
          sim.sweep(spec);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("did you mean 'ML'"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  EXPECT_THROW(embed::Simulation::from_string("<diagram/>").sweep({}), InputError);
}

TEST_F(EmbedStudies, TuneFindsTheOptimumOfBlocksimTune) {
  const Result cli = run({"tune", kCascade, "--vary", "Kp=50:300", "--objective", "iae", "--experiment", "ML=5",
                          "--max-evals", "10", "--t-end", "1.5", "--json", path("t.json").string(), "--quiet"});
  ASSERT_EQ(cli.code, 0) << cli.err;
  const auto expected = nlohmann::json::parse(slurp(path("t.json")));
  auto sim = embed::Simulation::from_file(kCascade);
  sim.options().t_end = 1.5;
  embed::TuneRequest request;
  request.vary = {{"Kp", 50, 300, std::nullopt}};
  request.objective = "iae";
  request.experiments = {{{{"ML", "5"}}, {}, {}, {}, {}, {}}};
  request.tuner.max_evals = 10;
  const embed::TuneOutcome o = sim.tune(request);
  EXPECT_EQ(o.result.evaluations, expected["evaluations"].get<int>());
  EXPECT_DOUBLE_EQ(o.result.best_value, expected["best_value"].get<double>());
  EXPECT_DOUBLE_EQ(o.result.best[0], expected["parameters"]["Kp"]["best"].get<double>());
  EXPECT_EQ(o.labels, std::vector<std::string>{"closed_loop_cascade(ML=5)"});
  EXPECT_TRUE(o.best.feasible);
}

TEST_F(EmbedStudies, ParametersListEveryScopeWithDocs) {
  auto sim = embed::Simulation::from_file(kCascade);
  sim.set("ML", 8.0);
  const std::vector<ParameterRecord> table = sim.parameters();
  const ParameterRecord* top = nullptr;
  const ParameterRecord* plant = nullptr;
  for (const auto& p : table) {
    if (p.name == "ML" && p.scope.empty()) top = &p;
    if (p.name == "ML" && p.scope == "plant") plant = &p;
  }
  ASSERT_TRUE(top && plant);
  EXPECT_EQ(top->value, 8.0);
  EXPECT_EQ(top->unit, "kg");
  EXPECT_EQ(top->doc, "load mass (2.5, 5 or 8 in the paper)");
  EXPECT_EQ(plant->value, 8.0);  // the instance's ML="ML", evaluated in the diagram's scope
  EXPECT_EQ(plant->text, "ML");
  EXPECT_FALSE(plant->doc.empty());
}

}  // namespace
}  // namespace blocksim
