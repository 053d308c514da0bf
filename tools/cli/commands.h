// The subcommands of `blocksim`. Each registers its options on the CLI11 app and
// returns the action to run once parsing succeeded; the action returns the exit code
// (tools/cli/exit_codes.h) or throws (run_reporting_errors maps the exception).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>

namespace blocksim::cli {

using Action = std::function<int()>;

Action add_run_command(CLI::App& app);
Action add_check_command(CLI::App& app);
Action add_blocks_command(CLI::App& app);
Action add_reproduce_paper_command(CLI::App& app);
Action add_tune_command(CLI::App& app);
Action add_fit_command(CLI::App& app);
Action add_sweep_command(CLI::App& app);
Action add_trim_command(CLI::App& app);
Action add_linearize_command(CLI::App& app);
Action add_bode_command(CLI::App& app);
Action add_new_block_command(CLI::App& app);
Action add_draw_command(CLI::App& app);
Action add_serve_command(CLI::App& app);

// Every subcommand above registered on `app`, each with its action. The actions own
// the state their options write into, so they must outlive the parse. main.cpp and
// the option parser's fuzz target both register through here.
std::map<CLI::App*, Action> add_all_commands(CLI::App& app);

}  // namespace blocksim::cli
