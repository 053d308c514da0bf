#include "tools/cli/commands.h"

#include <cassert>
#include <string>

namespace blocksim::cli {
namespace {

struct Command {
  const char* name;  // as its add function names the subcommand
  Action (*add)(CLI::App&);
};

constexpr Command kCommands[] = {
    {"run", add_run_command},       {"check", add_check_command},         {"blocks", add_blocks_command},
    {"reproduce-paper", add_reproduce_paper_command}, {"tune", add_tune_command}, {"fit", add_fit_command},
    {"sweep", add_sweep_command},   {"trim", add_trim_command},           {"linearize", add_linearize_command},
    {"bode", add_bode_command},     {"new-block", add_new_block_command}, {"draw", add_draw_command},
    {"serve", add_serve_command}};

void add_command(CLI::App& app, const Command& command, std::map<CLI::App*, Action>& actions) {
  Action action = command.add(app);
  CLI::App* sub = app.get_subcommands({}).back();
  assert(sub->get_name() == command.name);
  actions[sub] = std::move(action);
}

}  // namespace

std::map<CLI::App*, Action> add_all_commands(CLI::App& app) {
  std::map<CLI::App*, Action> actions;
  for (const Command& command : kCommands) add_command(app, command, actions);
  return actions;
}

std::map<CLI::App*, Action> add_commands_for(CLI::App& app, int argc, const char* const* argv) {
  const Command* named = nullptr;
  if (argc > 1)
    for (const Command& command : kCommands)
      if (argv[1] == std::string(command.name)) named = &command;
  if (!named) return add_all_commands(app);
  std::map<CLI::App*, Action> actions;
  for (const Command& command : kCommands) {
    if (&command == named) add_command(app, command, actions);
    else app.add_subcommand(command.name);  // by name only: a second command word still parses as one
  }
  return actions;
}

}  // namespace blocksim::cli
