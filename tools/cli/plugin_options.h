// --plugin FILE on the commands that read diagrams, and the BLOCKSIM_PLUGIN_PATH
// libraries: loaded before the command runs (framework/plugin.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace blocksim::cli {

// The commands that take --plugin: those that load diagrams or list block types.
void add_plugin_options(CLI::App& app, std::vector<std::string>& files);
// The search path's libraries, then each --plugin file (InputError naming the file).
void load_plugins(const std::vector<std::string>& files);

}  // namespace blocksim::cli
