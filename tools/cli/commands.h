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

// As add_all_commands when argv[1] is not a command's name (help, version, a
// mistake); otherwise that command in full and the others by name only, without
// their options: the parse and the messages are the same, and a run does not build
// the dozen other commands' options first (CLI11 took 3.3 M instructions for all of
// them, 1.9 % of a cascade run's solve; docs/performance.md, third pass).
std::map<CLI::App*, Action> add_commands_for(CLI::App& app, int argc, const char* const* argv);

}  // namespace blocksim::cli
