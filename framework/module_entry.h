// The entry point of a back-end module (module.h), in the module's own source only:
// it needs the generated framework/version.h (blocksim::version) for the ABI tag.
#pragma once

#include "framework/plugin_abi.h"

// In the module's entry file, at namespace scope: the ABI tag and the entry point
// returning `table` (an object of the table type the caller asks load_module for).
#define BLOCKSIM_DEFINE_MODULE(name, table)                                                        \
  extern "C" __attribute__((visibility("default"))) const char blocksim_plugin_abi_tag[];         \
  extern "C" const char blocksim_plugin_abi_tag[] = BLOCKSIM_ABI_TAG;                              \
  extern "C" __attribute__((visibility("default"))) const void* blocksim_module_##name() { return &(table); }
