// What every benchmark's command line shares, on CLI11 as `blocksim` uses it:
// --reps, --json and --diagram-dir, the run of the benchmark with its errors
// reported, and the JSON written atomically.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace blocksim::bench {

struct CommonOptions {
  int reps = 1;
  std::string json;         // "" for none
  std::string diagram_dir;  // where the shipped diagrams are
};

// --reps N (>= 1), --json FILE, --diagram-dir DIR, with `o`'s values as defaults.
void add_common_options(CLI::App& app, CommonOptions& o);

// Parses the command line into `app` and returns body()'s exit code: 2 for a bad
// option (CLI11's message), 1 for an exception, printed as "NAME: what".
int run_bench(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// `j` to `path`, complete or not at all (framework/io/output_files.h).
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace blocksim::bench
