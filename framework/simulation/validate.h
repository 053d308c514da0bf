// The sane range of every number in SimulationOptions, checked in one place: the
// loader's <simulation> attributes, the command-line options and simulate() all call
// these, so a setting means the same wherever it was given (docs/reliability.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "framework/simulation/options.h"

namespace blocksim {

class CompiledModel;

// Limits, and why they are where they are.
namespace limits {
inline constexpr double kMaxAbsTime = 1e15;        // [s]: t + eps stays distinct from t
inline constexpr double kMinRtol = 1e-15;          // below double precision CVODE cannot meet it
inline constexpr double kMaxRtol = 1.0;
inline constexpr double kMaxMaxSteps = 1e9;        // per output interval (a long)
inline constexpr double kMaxOutputRows = 5e7;      // rows kept in memory: 5e7 rows x 8 bytes x columns
inline constexpr double kMaxStreamedRows = 1e12;   // rows streamed to a file: the row count stays exact in a double
inline constexpr double kMaxFixedSteps = 1e9;      // rk4 steps over the span (~minutes per state)
inline constexpr double kMaxSampleHits = 1e8;      // hits of one discrete rate over the span
inline constexpr int kMaxConsecutiveCrossings = 1000000;
}  // namespace limits

// Why `value` is not acceptable for the setting `name` ("rtol", "atol", "max_step",
// "max_steps", "fixed_step", "output_interval", "t_start", "t_end",
// "output_times", "chatter_interval", "max_consecutive_crossings"); "" when it is.
// Each setting alone: the relations between them are validate()'s.
std::string setting_problem(const std::string& name, double value);

// Every number of `options` in range, and their relations (t_end > t0, output times
// within the span, the number of rows (kMaxStreamedRows: a run that streams its rows
// keeps none; validate_kept_rows where they are kept) and of rk4 steps bounded). Throws InputError
// "NAME: why" naming the setting (the caller adds where it came from).
void validate(const SimulationOptions& options);

// The discrete rates' hits over the span bounded (a 1e-300 s period is positive but
// would never end) and each period resolvable at the span's times; InputError naming
// a block of the rate otherwise.
void validate_sample_rates(const CompiledModel& model, const SimulationOptions& options);

// The result's memory (rows x columns x 8 bytes) against the limit of
// result_memory_limit(); InputError saying both when it does not fit.
void validate_result_size(size_t rows, size_t columns);
// Rows gathered in memory (simulate() without sinks: Python, sweeps, the tuner): at
// most kMaxOutputRows, "output_interval: ..." InputError otherwise, and
// validate_result_size.
void validate_kept_rows(size_t rows, size_t columns);
// Half of the machine's physical memory: a result kept in memory (simulate()
// without sinks: Python, sweeps, the tuner) is held whole, and the model needs room
// beside it. `blocksim run` streams its rows instead (row_sink.h) and is not held to it.
double result_memory_limit();

}  // namespace blocksim
