// The ranges of the simulation settings (framework/simulation/validate.h): each
// boundary on both sides, the relations between settings, and the memory estimate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/simulation/options.h"
#include "framework/simulation/validate.h"

namespace blocksim {
namespace simulation_validate_test {

using ::testing::HasSubstr;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SettingProblem, AcceptsTheEdgesOfEachRangeAndRefusesJustOutside) {
  EXPECT_EQ(setting_problem("rtol", 1e-15), "");
  EXPECT_EQ(setting_problem("rtol", 1), "");
  EXPECT_THAT(setting_problem("rtol", 0), HasSubstr("must be a number in [1e-15, 1], got 0"));
  EXPECT_THAT(setting_problem("rtol", -1e-6), HasSubstr("got -1e-06"));
  EXPECT_THAT(setting_problem("rtol", 1.5), HasSubstr("got 1.5"));
  EXPECT_EQ(setting_problem("atol", 0), "");  // 0: the same as rtol
  EXPECT_THAT(setting_problem("atol", -1), HasSubstr("must be a number in [0, 1e+10]"));
  EXPECT_EQ(setting_problem("max_step", 0), "");  // 0: unlimited
  EXPECT_THAT(setting_problem("max_step", -0.1), HasSubstr("got -0.1"));
  EXPECT_THAT(setting_problem("fixed_step", 0), HasSubstr("must be a number > 0"));
  EXPECT_EQ(setting_problem("max_steps", 1), "");
  EXPECT_EQ(setting_problem("max_steps", 1e9), "");
  EXPECT_THAT(setting_problem("max_steps", 1e9 + 1), HasSubstr("whole number in [1, 1e+09]"));
  EXPECT_THAT(setting_problem("max_steps", 2.5), HasSubstr("whole number"));
  EXPECT_EQ(setting_problem("t_end", 1e15), "");
  EXPECT_THAT(setting_problem("t_end", 1.1e15), HasSubstr("must be a number in [-1e+15, 1e+15] s"));
  EXPECT_THAT(setting_problem("no_such_setting", 1), HasSubstr("is not a simulation setting"));
}

TEST(SettingProblem, RefusesNaNAndInfinityEverywhere) {
  for (const char* name : {"t_start", "t_end", "rtol", "atol", "max_step", "fixed_step", "max_steps", "output_interval",
                           "output_times", "chatter_interval", "max_consecutive_crossings"}) {
    EXPECT_NE(setting_problem(name, kNaN), "") << name;
    EXPECT_NE(setting_problem(name, kInf), "") << name;
    EXPECT_NE(setting_problem(name, -kInf), "") << name;
  }
}

void expect_invalid(const SimulationOptions& o, const std::string& message) {
  EXPECT_THAT([&] { validate(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr(message)));
}

TEST(Validate, RelationsBetweenSettings) {
  SimulationOptions o;
  EXPECT_NO_THROW(validate(o));  // the defaults are valid
  o.t_end = o.t0;
  expect_invalid(o, "t_end: t_end must be greater than the start time (0 s)");
  o = {};
  o.output_times = {0, kNaN, 1};  // used to spin the output loop forever
  expect_invalid(o, "output_times: must be a number");
  o.output_times = {0, 11};
  expect_invalid(o, "output_times: output time 11 is outside [0, 10]");
  o = {};
  o.output_interval = 1e-7;  // 1e8 rows over 10 s: streamed, they are not kept (validate_kept_rows)
  EXPECT_NO_THROW(validate(o));
  o.output_interval = 1e-12;  // 1e13 rows, past the count a double keeps exact
  expect_invalid(o, "output_interval: output interval 1e-12 s gives more than 1e+12 rows over 10 s");
  o = {};
  o.solver.method = SolverMethod::Rk4;
  o.solver.fixed_step = 1e-9;  // 1e10 steps; the cast to a step count was undefined far below
  expect_invalid(o, "fixed_step: rk4 step 1e-09 s gives 1e+10 steps over 10 s, more than 1e+09");
  o.solver.method = SolverMethod::CvodeBdf;  // the rk4 step means nothing to CVODE
  EXPECT_NO_THROW(validate(o));
}

TEST(Validate, OutputTimesCallsItFirst) {
  SimulationOptions o;
  o.solver.rtol = -1;
  EXPECT_THAT([&] { output_times(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("rtol: must be")));
}

TEST(ValidateKeptRows, RefusesMoreThan5e7RowsAndWhatCannotFit) {
  EXPECT_NO_THROW(validate_kept_rows(50000000, 2));
  EXPECT_THAT([&] { validate_kept_rows(50000001, 2); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("output_interval: the output grid has 5e+07 rows")));
  const size_t rows = static_cast<size_t>(result_memory_limit() / 8.0 / 1000.0) + 1000;  // 1000 columns: just over
  if (static_cast<double>(rows) <= limits::kMaxOutputRows) {
    EXPECT_THAT([&] { validate_kept_rows(rows, 1000); },
                ::testing::ThrowsMessage<InputError>(HasSubstr("columns x 8 bytes")));
  }
}

TEST(ValidateResultSize, RefusesWhatCannotFitWithBothFigures) {
  EXPECT_NO_THROW(validate_result_size(1000, 10));
  const double limit = result_memory_limit();
  ASSERT_GT(limit, 1e8);
  const size_t rows = static_cast<size_t>(limit / 8.0 / 100.0) + 1000;  // 100 columns: just over the limit
  EXPECT_THAT([&] { validate_result_size(rows, 100); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("columns x 8 bytes")));
}

TEST(NearNames, BoundedForLongNamesAndStillFindsTypos) {
  // Three rows of the table give the same distances as the whole table did.
  EXPECT_EQ(near_names("Kp", {"Kp", "Ki", "Kd"}), (std::vector<std::string>{"Kp"}));
  EXPECT_EQ(near_names("tua", {"tau", "K"}), (std::vector<std::string>{"tau"}));  // a swap of neighbours
  EXPECT_EQ(near_names("chamberAA", {"chamberA", "chamberB"}), (std::vector<std::string>{"chamberA"}));
  // A 20,000-letter name is compared with nothing (it took 3 GB per candidate).
  EXPECT_TRUE(near_names(std::string(20000, 'K'), {"K", std::string(20000, 'K')}).empty());
}

}  // namespace
}  // namespace blocksim
