#include "framework/io/plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>

#include "framework/error.h"

namespace blocksim {
namespace plot_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fresh directory per test, removed afterwards.
class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("blocksim-plot-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_csv(const std::string& name, bool with_data = true) {
    const fs::path p = dir_ / name;
    std::ofstream out(p);
    out << "time,x,x_ref,PA,PB\n";
    for (int k = 0; with_data && k <= 200; ++k) {
      const double t = 0.01 * k;
      out << t << "," << 0.25 + 0.1 * (1 - std::exp(-t)) << ",0.35," << 1e5 + 4e5 * t / 2 << ","
          << 1e5 << "\n";
    }
    return p;
  }

  // Files in the directory other than the ones a test made on purpose.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static bool is_png(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::string head(8, '\0');
    in.read(head.data(), 8);
    return in && head == std::string("\x89PNG\r\n\x1a\n", 8);
  }

  fs::path dir_;
};

TEST_F(PlotTest, DrawsAPngWithOnePanelPerUnit) {
  const fs::path csv = write_csv("run.csv");
  const fs::path png = dir_ / "run.png";
  // A quote in the title and underscores in names must survive gnuplot's quoting.
  plot_csv(default_plot(csv, png, "it's the 'cascade' x_ref step", {"x", "x_ref", "PA", "PB"},
                        {"m", "m", "Pa", "Pa"}));
  ASSERT_TRUE(fs::exists(png));
  EXPECT_TRUE(is_png(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_EQ(entries(), (std::vector<std::string>{"run.csv", "run.png"}));  // no temp files left
}

TEST_F(PlotTest, HonoursAnExplicitPanelLayoutAndXRange) {
  PlotSpec spec;
  spec.csv = write_csv("run.csv");
  spec.png = dir_ / "zoom.png";
  spec.title = "zoom";
  spec.panels.push_back({{{"x", "position", {}}, {"x_ref", "reference", {}}}, "x [m]", {{0.5, 1.5}}});
  plot_csv(spec);
  EXPECT_TRUE(is_png(spec.png));
}

TEST_F(PlotTest, UnknownColumnIsReportedBeforeGnuplotRuns) {
  PlotSpec spec = default_plot(write_csv("run.csv"), dir_ / "run.png", "t", {"x", "xx"},
                               {"m", "m"});
  // A gnuplot that cannot start would give IoError: getting the invalid_argument
  // proves the header was checked first.
  spec.gnuplot = "/nonexistent/gnuplot";
  try {
    plot_csv(spec);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown column 'xx'"));
    EXPECT_THAT(e.what(), HasSubstr("(columns: x, x_ref, PA, PB)"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "run.png"));
}

TEST_F(PlotTest, CsvWhoseFirstColumnIsNotTimeIsRejected) {
  const fs::path p = dir_ / "bad.csv";
  std::ofstream(p) << "t,x\n0,1\n1,2\n";
  EXPECT_THROW(
      {
        try {
          plot_csv(default_plot(p, dir_ / "bad.png", "bad", {"x"}, {"m"}));
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("first column must be 'time', got 't'"));
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(plot_csv(default_plot(dir_ / "missing.csv", dir_ / "m.png", "m", {"x"}, {"m"})), IoError);
}

TEST_F(PlotTest, MissingGnuplotIsAnIoErrorAndWritesNothing) {
  PlotSpec spec = default_plot(write_csv("run.csv"), dir_ / "run.png", "t", {"x"}, {"m"});
  spec.gnuplot = "blocksim-no-such-gnuplot";
  try {
    plot_csv(spec);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot run 'blocksim-no-such-gnuplot'"));
    EXPECT_THAT(e.what(), HasSubstr("apt-get install gnuplot-nox"));
  }
  EXPECT_EQ(entries(), (std::vector<std::string>{"run.csv"}));
}

TEST_F(PlotTest, GnuplotFailureKeepsTheOldPngAndReportsGnuplotsMessage) {
  const fs::path csv = write_csv("empty.csv", /*with_data=*/false);  // header only
  const fs::path png = dir_ / "empty.png";
  std::ofstream(png) << "previous plot";
  try {
    plot_csv(default_plot(csv, png, "empty", {"x"}, {"m"}));
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot failed"));
    EXPECT_THAT(e.what(), HasSubstr("line"));  // gnuplot's own diagnostic, with its line
  }
  std::ifstream in(png);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "previous plot");
  EXPECT_EQ(entries(), (std::vector<std::string>{"empty.csv", "empty.png"}));
}

// What gnuplot is asked to draw: a stand-in "gnuplot" keeps the script and fails.
TEST_F(PlotTest, SeriesColoursReachTheScriptAndOthersFollowTheCycle) {
  const fs::path kept = dir_ / "script.gp", fake = dir_ / "fake-gnuplot";
  std::ofstream(fake) << "#!/bin/sh\ncp \"$1\" '" << kept.string() << "'\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  PlotSpec spec = default_plot(write_csv("run.csv"), dir_ / "run.png", "t", {"x", "x_ref"}, {"m", "m"});
  spec.panels[0].series[0].colour = "#d55e00";
  spec.gnuplot = fake.string();
  EXPECT_THROW(plot_csv(spec), IoError);
  std::ifstream in(kept);
  const std::string script(std::istreambuf_iterator<char>(in), {});
  EXPECT_THAT(script, HasSubstr("using 1:2 with lines linewidth 1.5 linecolor rgb '#d55e00' title 'x'"));
  EXPECT_THAT(script, HasSubstr("using 1:3 with lines linewidth 1.5 title 'x_ref'"));
}

TEST(DefaultPlot, GroupsSignalsByUnitInOrderOfFirstAppearance) {
  const PlotSpec spec = default_plot("a.csv", "a.png", "A", {"time", "u", "x", "PA", "x_ref", "k"},
                                     {"s", "V", "m", "Pa", "m", ""});
  ASSERT_EQ(spec.panels.size(), 4u);
  EXPECT_EQ(spec.panels[0].y_label, "u [V]");
  EXPECT_EQ(spec.panels[1].y_label, "x, x_ref [m]");
  EXPECT_EQ(spec.panels[2].y_label, "PA [Pa]");
  EXPECT_EQ(spec.panels[3].y_label, "k [-]");
  ASSERT_EQ(spec.panels[1].series.size(), 2u);
  EXPECT_EQ(spec.panels[1].series[1].column, "x_ref");
  EXPECT_EQ(spec.panels[1].series[1].label, "x_ref");
  EXPECT_EQ(spec.title, "A");
}

TEST(DefaultPlot, RejectsMismatchedUnitsAndEmptySignalLists) {
  EXPECT_THROW(default_plot("a.csv", "a.png", "A", {"x", "v"}, {"m"}), std::invalid_argument);
  EXPECT_THROW(default_plot("a.csv", "a.png", "A", {"time"}, {"s"}), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim
