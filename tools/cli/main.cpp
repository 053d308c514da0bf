// blocksim: run, check and list block diagrams. Exit codes: 0 success, 2 bad input
// (XML, parameters, command line), 3 solver failure, 4 I/O failure (an output
// that cannot be written).
#include <iostream>
#include <map>

#include "framework/error.h"
#include "tools/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"blocksim: block-diagram simulation of physical control systems"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blocksim 0.1");
  std::map<CLI::App*, blocksim::cli::Action> actions;
  auto add = [&](blocksim::cli::Action (*make)(CLI::App&)) {
    blocksim::cli::Action action = make(app);
    actions[app.get_subcommands({}).back()] = std::move(action);
  };
  add(blocksim::cli::add_run_command);
  add(blocksim::cli::add_check_command);
  add(blocksim::cli::add_blocks_command);
  add(blocksim::cli::add_reproduce_paper_command);
  add(blocksim::cli::add_tune_command);
  add(blocksim::cli::add_sweep_command);
  add(blocksim::cli::add_trim_command);
  add(blocksim::cli::add_linearize_command);
  add(blocksim::cli::add_bode_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "blocksim: error: " << e.what() << "\n(run 'blocksim --help' for usage)\n";
    return 2;
  }
  try {
    for (auto* sub : app.get_subcommands())
      if (auto it = actions.find(sub); it != actions.end()) return it->second();
    return 2;
  } catch (const blocksim::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const blocksim::IoError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  } catch (const blocksim::SolverError& e) {
    std::cerr << "error: solver failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
