#include "tools/cli/plugin_options.h"

#include "framework/plugin.h"

namespace blocksim::cli {

void add_plugin_options(CLI::App& app, std::vector<std::string>& files) {
  for (const char* command : {"run", "check", "blocks", "tune", "fit", "sweep"})
    app.get_subcommand(command)->add_option(
        "--plugin", files,
        "block library to load (libNAME.so built with blocksim_add_block_library; repeatable); "
        "the libraries in $BLOCKSIM_PLUGIN_PATH are loaded too");
}

void load_plugins(const std::vector<std::string>& files) {
  load_plugins_from_search_path();
  for (const std::string& file : files) load_plugin(resolve_plugin_file(file, "."));
}

}  // namespace blocksim::cli
