// Block libraries loaded at run time ("plugins"): shared modules built with
// blocksim_add_block_library (cmake/blocksim_block_library.cmake) whose blocks then
// register exactly as built-in ones. Loaded by `--plugin FILE`, by every library in
// the directories of BLOCKSIM_PLUGIN_PATH, and by <plugin file="..."/> in a diagram or
// library (relative to that file).
//
// Loading a library: dlopen(RTLD_NOW | RTLD_LOCAL) runs its static initialisers, which
// only fill the library's own list (framework/registry.h, BLOCKSIM_PLUGIN); then its
// ABI tag (framework/plugin_abi.h) is compared with blocksim's, then every type it
// brings is checked against the registry, and only then does blocksim call the
// library's blocksim_plugin_register to take the types. Every failure is an
// InputError naming the file (exit 2) and leaves the registry as it was: a missing
// or unloadable file (with the dynamic loader's message), an incompatible library,
// a block type defined twice (both sources named). A library loaded once stays
// loaded (its blocks' code lives there); loading it again is a no-op.
#pragma once

#include <string>
#include <vector>

#include "framework/error.h"

namespace blocksim {

// The environment variable holding the ':'-separated directories of block libraries.
inline constexpr const char* kPluginPathVariable = "BLOCKSIM_PLUGIN_PATH";

struct LoadedPlugin {
  std::string file;                      // canonical path
  std::vector<std::string> block_types;  // as registered, in the library's order
};

// This blocksim's ABI tag: "blocksim 0.2; gcc 12; libstdc++ 12 cxx11-abi 1".
std::string plugin_abi_tag();

// Loads one block library. `file` is used as given (made absolute, so the dynamic
// loader's own search path plays no part); `requested_by` names the diagram line or
// option that asked for it, for messages ("" when the file speaks for itself).
const LoadedPlugin& load_plugin(const std::string& file, const SourceLocation& requested_by = {});

// Where a <plugin file="..."/> or --plugin names a library: relative to `base_dir`
// when it is there; a bare file name not found there is looked for in the
// BLOCKSIM_PLUGIN_PATH directories; otherwise base_dir/file (which then fails to load,
// saying so).
std::string resolve_plugin_file(const std::string& file, const std::string& base_dir);

// Loads every lib*.so in the BLOCKSIM_PLUGIN_PATH directories (each directory in name
// order; an unset or empty variable loads nothing, a directory that does not exist is
// an error naming the variable).
void load_plugins_from_search_path();

// Every library loaded so far, in load order.
const std::vector<LoadedPlugin>& loaded_plugins();

}  // namespace blocksim
