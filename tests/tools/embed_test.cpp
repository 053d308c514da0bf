// The embedding API (framework/embed/blocksim.h) against `blocksim run`: the same
// diagram and overrides give the CSV's every cell (as the CSV prints it), its event
// log and its solver statistics; a bad diagram gives the CLI's FILE:LINE message.
#include "framework/embed/blocksim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/tools/cli_support.h"

namespace blocksim {
namespace embed_test {

using cli_testing::slurp;

const std::string kBall = BLOCKSIM_SOURCE_DIR "/diagrams/examples/bouncing_ball.xml";

std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) rows.back().push_back(cell);
  }
  return rows;
}

class Embed : public cli_testing::CliTest {};

TEST_F(Embed, ColumnsEventsAndStatisticsMatchBlocksimRun) {
  const Result cli = run({"run", kBall, "--set", "restitution=0.7", "--t-end", "2", "--out", path("ball.csv").string(),
                          "--events", path("events.csv").string(), "--json", path("ball.json").string(), "--quiet"});
  ASSERT_EQ(cli.code, 0) << cli.err;

  auto sim = embed::Simulation::from_file(kBall);
  sim.set("restitution", 0.7);
  sim.options().t_end = 2.0;
  const embed::Result result = sim.run();
  ASSERT_FALSE(result.failure());

  const auto cells = csv_cells(slurp(path("ball.csv")));
  ASSERT_EQ(cells.front(), result.column_names());
  ASSERT_EQ(cells.size(), result.rows() + 1);
  for (size_t c = 0; c < result.column_names().size(); ++c) {
    const auto& column = result.column(result.column_names()[c]);
    // The CSV's shortest round-trip text reads back as the very same double.
    for (size_t r = 0; r < result.rows(); ++r) ASSERT_EQ(std::stod(cells[r + 1][c]), column[r]) << "row " << r;
  }
  EXPECT_EQ(result.unit("h"), "m");

  const auto events = csv_cells(slurp(path("events.csv")));
  ASSERT_EQ(events.size(), result.events().size() + 1);
  ASSERT_GE(result.events().size(), 2u);  // bounces at 0.4515 s and 1.0836 s with e = 0.7
  for (size_t k = 0; k < result.events().size(); ++k)
    EXPECT_DOUBLE_EQ(std::stod(events[k + 1][0]), result.events()[k].time);

  const auto json = nlohmann::json::parse(slurp(path("ball.json")));
  for (const char* name : {"steps", "rhs_evals", "jac_evals", "restarts"})
    EXPECT_EQ(result.statistic(name), json["solver"][name].get<double>()) << name;
  for (const char* name : {"crossings", "root_evals", "sample_hits"})
    EXPECT_EQ(result.statistic(name), json["events"][name].get<double>()) << name;
}

TEST_F(Embed, FirstBounceIsWhereFreeFallReachesTheFloor) {
  const embed::Result result = embed::Simulation::from_file(kBall).run();
  ASSERT_FALSE(result.events().empty());
  EXPECT_NEAR(result.events().front().time, std::sqrt(2 * 1.0 / 9.81), 1e-6);
}

TEST_F(Embed, MetricsAreTheCliMetrics) {
  const std::string lag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";
  const Result cli = run({"run", lag, "--metrics", "step", "--signal", "y", "--ref", "u", "--json",
                          path("lag.json").string(), "--out", path("lag.csv").string(), "--quiet"});
  ASSERT_EQ(cli.code, 0) << cli.err;
  const auto expected = nlohmann::json::parse(slurp(path("lag.json")))["metrics"];
  const auto metrics = embed::Simulation::from_file(lag).run().metrics("step", "y", "u");
  for (const auto& [name, value] : metrics) {
    ASSERT_TRUE(expected.contains(name)) << name;
    if (value) EXPECT_DOUBLE_EQ(*value, expected[name].get<double>()) << name;
    else EXPECT_TRUE(expected[name].is_null()) << name;
  }
  // y = K (1 - exp(-t/tau)), K = 2, judged against the unit step u: 10 % and 90 % of
  // it are y = 0.1 and 0.9, reached at tau ln(1/0.95) and tau ln(1/0.55) after the step.
  EXPECT_NEAR(*metrics.at("rise_time_s"), 0.5 * std::log(0.95 / 0.55), 2e-3);
}

TEST_F(Embed, ABadDiagramThrowsTheCliMessage) {
  const std::string xml = "<diagram name=\"bad\">\n  <block type=\"Gian\" name=\"g\"/>\n</diagram>\n";
  {
    std::ofstream(path("bad.xml")) << xml;
  }
  const Result cli = run({"check", path("bad.xml").string()});
  ASSERT_EQ(cli.code, 2);
  try {
    embed::Simulation::from_string(xml, path("bad.xml").string()).run();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()) + "\n", cli.err);
    EXPECT_NE(cli.err.find("bad.xml:2: error: block 'g': unknown block type 'Gian'"), std::string::npos) << cli.err;
  }
}

TEST_F(Embed, AnUnknownColumnOrStatisticNamesTheChoices) {
  const embed::Result result = embed::Simulation::from_file(kBall).run();
  EXPECT_THROW(result.column("height"), InputError);
  try {
    result.statistic("stepz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blocksim
