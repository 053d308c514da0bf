// reproduce-paper: the study covers every mass, frequency and controller, its
// tables agree with metrics computed independently from the runs' own signals, the
// JSON has the documented shape, and --out-dir gives every CSV and the nine figures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "framework/io/html_report.h"
#include "tools/cli/paper_report.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::paper {
namespace reproduce_paper_test {

namespace fs = std::filesystem;

const Study& study() {
  static const Study s = [] {
    Options o;
    o.diagram_dir = BLOCKSIM_SOURCE_DIR "/diagrams";
    o.jobs = 2;
    o.with_figure_runs = true;
    return run_study(o);
  }();
  return s;
}

const Run& run_named(const std::string& name) {
  for (const auto& r : study().runs)
    if (r.name == name) return r;
  throw std::out_of_range(name);
}

TEST(ReproducePaper, CoversEveryCaseOfTablesTwoAndThree) {
  EXPECT_EQ(study().table2.size(), kMasses.size() * kControllers.size());
  EXPECT_EQ(study().table3.size(), kMasses.size() * kFrequencies.size());
  EXPECT_EQ(study().runs.size(), 6u + 18u + 4u);
}

TEST(ReproducePaper, StepMetricsMatchAHandComputationFromTheRun) {
  for (const auto& row : study().table2) {
    const SimulationResult& r = run_named("e2_" + row.controller + "_ML" + key(row.ML)).outcome.result;
    auto t = r.column("time"), x = r.column("x");
    // Steady-state error: mean error over the last second (uniform 1 ms grid).
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t.back() - 1.0) sum += 0.35 - x[i], ++n;
    EXPECT_NEAR(row.m.steady_state_error, std::abs(sum / n), 2e-5) << row.controller << " " << row.ML;
    // Overshoot from the largest sample.
    double peak = *std::max_element(x.begin(), x.end());
    EXPECT_NEAR(row.m.overshoot_percent, std::max(0.0, (peak - 0.35) / 0.1 * 100), 1e-9);
    // Rise time: the 10 % and 90 % crossings lie between samples.
    size_t i10 = 0, i90 = 0;
    while (x[i10] < 0.26) ++i10;
    while (x[i90] < 0.34) ++i90;
    ASSERT_TRUE(row.m.rise_time);
    EXPECT_NEAR(*row.m.rise_time, t[i90] - t[i10], 2e-3);
  }
}

TEST(ReproducePaper, TrackingRmseIsTheRmsOfTheLoggedError) {
  for (const auto& row : study().table3) {
    const SimulationResult& r = run_named("e3_cascade_ML" + key(row.ML) + "_f" + key(row.f)).outcome.result;
    double s = 0;
    for (double e : r.column("e")) s += e * e;
    EXPECT_NEAR(row.rmse_cascade_mm, 1e3 * std::sqrt(s / static_cast<double>(r.rows())), 0.01);
    EXPECT_LT(row.rmse_cascade_mm, row.rmse_pid_mm);  // the paper's claim holds in every case
  }
}

TEST(ReproducePaper, JsonHasTheDocumentedShape) {
  nlohmann::json j = tables_json(study());
  for (const char* m : {"2.5", "5", "8"}) {
    for (const char* c : {"cascade", "pid"}) {
      const auto& cell = j["table2"][m][c];
      EXPECT_TRUE(cell["tr"].is_number());
      EXPECT_TRUE(cell["ts"].is_number() || cell["ts"].is_null());
      EXPECT_TRUE(cell["os"].is_number());
      EXPECT_TRUE(cell["ess_mm"].is_number());
    }
    for (const char* f : {"0.2", "0.5", "1"}) {
      const auto& pair = j["table3_rmse_mm"][m][f];
      ASSERT_TRUE(pair.is_array());
      EXPECT_EQ(pair.size(), 2u);
    }
  }
  // Not settled is null, not a number.
  for (const auto& row : study().table2)
    EXPECT_EQ(j["table2"][key(row.ML)][row.controller]["ts"].is_null(), !row.m.settling_time);
}

TEST(ReproducePaper, OutDirHoldsEveryCsvAndNineFigures) {
  // A directory of this test's own: a fixed name was shared with every other build
  // of the project running its tests at the same time, which removed it midway.
  std::string pattern = (fs::temp_directory_path() / "blocksim_paper_XXXXXX").string();
  ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
  const fs::path dir = pattern;
  auto figures = write_outputs(study(), dir.string());
  EXPECT_EQ(figures.size(), 9u);
  for (const auto& f : figures) {
    std::ifstream in(f, std::ios::binary);
    char sig[4] = {};
    in.read(sig, 4);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << f;
  }
  for (const auto& r : study().runs) EXPECT_TRUE(fs::exists(dir / "csv" / (r.name + ".csv"))) << r.name;
  fs::remove_all(dir);
}

// --report: Tables 2 and 3, then every run with its plots, each diagram drawn once.
TEST(ReproducePaper, ReportIsTheWholeStudyOnOnePage) {
  const std::vector<std::pair<std::string, Study>> studies{{"paper", study()}};
  const HtmlReport report = cli::paper_report(studies);
  ASSERT_EQ(report.tables.size(), 2u);
  EXPECT_EQ(report.tables[0].rows.size(), study().table2.size());
  EXPECT_EQ(report.tables[1].rows.size(), study().table3.size());
  ASSERT_EQ(report.runs.size(), study().runs.size());
  std::set<std::string> files;
  size_t drawn = 0;
  for (size_t k = 0; k < report.runs.size(); ++k) {
    files.insert(study().runs[k].outcome.file);
    drawn += !report.runs[k].drawing_svg.empty();
    EXPECT_EQ(report.runs[k].result, &studies[0].second.runs[k].outcome.result);
    EXPECT_THAT(report.runs[k].heading, ::testing::StartsWith(study().runs[k].name + " (paper gains)"));
  }
  EXPECT_EQ(drawn, files.size());
  std::ostringstream out;
  write_html_report(out, report);
  const std::string html = out.str();
  size_t sections = 0, svgs = 0;
  for (size_t at = html.find("<section class=\"run\""); at != std::string::npos; at = html.find("<section class=\"run\"", at + 1)) ++sections;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++svgs;
  EXPECT_EQ(sections, study().runs.size());
  EXPECT_EQ(svgs, files.size());
  EXPECT_NE(html.find("<caption>Table 2 (paper gains): step responses (E2)</caption>"), std::string::npos);
}

}  // namespace
}  // namespace blocksim::paper
