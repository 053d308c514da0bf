// blocksim: run, check and list block diagrams. Exit codes: tools/cli/exit_codes.h.
#include <iostream>
#include <map>

#include "framework/module.h"
#include "framework/version.h"
#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/plugin_options.h"

int main(int argc, char** argv) {
  CLI::App app{"blocksim: block-diagram simulation of physical control systems"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blocksim " BLOCKSIM_VERSION_STRING);
  const std::map<CLI::App*, blocksim::cli::Action> actions = blocksim::cli::add_commands_for(app, argc, argv);
  std::vector<std::string> plugins;
  blocksim::cli::add_plugin_options(app, plugins);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "blocksim: error: " << e.what() << "\n(run 'blocksim --help' for usage)\n";
    return blocksim::cli::kExitBadInput;
  }
  return blocksim::cli::run_reporting_errors([&] {
    blocksim::cli::load_plugins(plugins);
    for (auto* sub : app.get_subcommands())
      if (auto it = actions.find(sub); it != actions.end()) {
        try {
          return it->second();
        } catch (const blocksim::ModuleUnavailable& e) {  // a back-end this command needs (exit 4)
          throw blocksim::ModuleUnavailable("blocksim " + sub->get_name() + ": " + e.what());
        }
      }
    return int{blocksim::cli::kExitBadInput};
  });
}
