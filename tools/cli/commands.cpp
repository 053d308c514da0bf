#include "tools/cli/commands.h"

namespace blocksim::cli {

std::map<CLI::App*, Action> add_all_commands(CLI::App& app) {
  std::map<CLI::App*, Action> actions;
  for (auto add : {add_run_command, add_check_command, add_blocks_command, add_reproduce_paper_command,
                   add_tune_command, add_fit_command, add_sweep_command, add_trim_command, add_linearize_command,
                   add_bode_command, add_new_block_command, add_draw_command, add_serve_command}) {
    Action action = add(app);
    actions[app.get_subcommands({}).back()] = std::move(action);
  }
  return actions;
}

}  // namespace blocksim::cli
