// `blocksim fit` as a user runs it: noisy data of a first-order lag fitted back to its
// parameters with a parameter file, JSON and plots; a metric target fitted to its
// closed form (rise time tau ln 9); malformed options and data files exit 2 naming
// the option or FILE:LINE, and write nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_support.h"

namespace blocksim {
namespace fit_cli_test {

namespace fs = std::filesystem;
using cli_testing::slurp;
using ::testing::HasSubstr;

const std::string kLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";

class FitCli : public cli_testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // y = K (1 - exp(-(t - 0.5)/tau)) after the step at 0.5 s, K = 2, tau = 0.5, every
    // 40 ms, plus N(0, 0.02) noise.
    data_ = path("lag.csv").string();
    std::ofstream out(data_);
    out << "t,y_meas\n";
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int i = 0; i <= 100; ++i) {
      double t = 0.04 * i, y = t > 0.5 ? 2 * (1 - std::exp(-(t - 0.5) / 0.5)) : 0.0;
      out << t << "," << y + noise(random) << "\n";
    }
  }
  std::string data_;
};

TEST_F(FitCli, FitsNoisyDataAndWritesParametersJsonAndPlots) {
  const std::string params = path("fit.xml"), json = path("fit.json"), plots = path("plots");
  Result r = run({"fit", kLag, "--vary", "K=0.5:5:1.2", "--vary", "tau=0.05:3:1", "--data", data_, "--time-column",
                  "t", "--match", "y=y_meas:0.02", "--out", params, "--json", json, "--plot", plots, "-q"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("fit: first_order_lag, 2 parameters, 1 experiment, 101 residuals"));
  auto j = nlohmann::json::parse(slurp(json));
  const std::vector<double> truth{2.0, 0.5};
  for (size_t k = 0; k < 2; ++k) {
    const auto& p = j["parameters"][k];
    EXPECT_LT(std::abs(p["estimate"].get<double>() - truth[k]), 2 * p["standard_error"].get<double>()) << p.dump();
    EXPECT_TRUE(p["identifiable"].get<bool>());
  }
  EXPECT_NEAR(std::sqrt(j["residual_variance"].get<double>()), 1.0, 0.2);
  EXPECT_THAT(slurp(params), HasSubstr("<param name=\"K\" value=\""));
  EXPECT_THAT(slurp(params), HasSubstr("standard error"));
  // The parameter file loads where tune's do.
  Result again = run({"run", kLag, "--params", params, "--out", path("again.csv").string()});
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(fs::path(plots) / "1_first_order_lag.png"));
  EXPECT_THAT(slurp(fs::path(plots) / "1_first_order_lag_data.csv"), HasSubstr("time,y_meas\n0,"));
}

// K = 1: the 10-90 % rise time of the lag is tau ln 9, so 0.4394 s means tau = 0.2 s.
TEST_F(FitCli, FitsAMetricTargetToItsClosedForm) {
  const std::string json = path("target.json");
  Result r = run({"fit", kLag, "--set", "K=1", "--vary", "tau=0.05:2:1", "--signal", "y", "--ref", "u", "--target",
                  "rise_time_s=0.43944:0.01", "--json", json, "-q"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("direct+levenberg-marquardt"));  // metric targets start with a global stage
  auto j = nlohmann::json::parse(slurp(json));
  EXPECT_NEAR(j["parameters"][0]["estimate"].get<double>(), 0.2, 2e-3);
}

TEST_F(FitCli, BadInputExits2NamingTheOptionAndWritesNothing) {
  const std::string out = path("never.xml");
  auto bad_rows = path("bad.csv");
  std::ofstream(bad_rows) << "time,y_meas\n0,0\n0.1,oops\n";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"--vary", "K=0.5:5", "--data", data_, "--time-column", "t", "--match", "y=nope"}, "no column 'nope'"},
      {{"--vary", "K=0.5:5", "--data", data_, "--time-column", "t", "--match", "yy=y_meas"},
       "needs a logged column 'yy'"},
      {{"--vary", "Kay=0.5:5", "--data", data_, "--time-column", "t", "--match", "y=y_meas"}, "--vary"},
      {{"--vary", "K=0.5:5", "--data", data_, "--time-column", "t", "--match", "y=y_meas:-1"},
       "--match 'y=y_meas:-1': the noise level must be positive"},
      {{"--vary", "K=0.5:5", "--target", "rise_tme_s=0.3"}, "did you mean 'rise_time_s'"},
      {{"--vary", "K=0.5:5", "--data", bad_rows.string(), "--match", "y=y_meas"},
       "bad.csv:3: error: column 'y_meas': 'oops' is not a finite number"},
      {{"--vary", "K=0.5:5", "--data", data_, "--time-column", "t"}, "data without --match"},
      {{"--vary", "K=0.5:5"}, "nothing to fit to"},
      {{"--vary", "initial:lag.xx=-1:1", "--data", data_, "--time-column", "t", "--match", "y=y_meas"},
       "no state 'lag.xx' (did you mean 'lag.x'?)"},
      {{"--vary", "K=0.5:5", "--experiment", "objective:ise", "--target", "rise_time_s=1"}, "tune's"},
  };
  for (const auto& c : cases) {
    Result r = run(cli_testing::with_args(cli_testing::with_args({"fit", kLag}, c.args), {"--out", out, "-q"}));
    EXPECT_EQ(r.code, 2) << c.message << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_FALSE(fs::exists(out)) << c.message;
  }
}

}  // namespace
}  // namespace blocksim
