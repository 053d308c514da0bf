// Compiled into every block library by blocksim_add_block_library (with BLOCKSIM_PLUGIN
// defined): the ABI tag blocksim checks when it loads the library, and the entry point
// it calls once the tag matches. Until then the blocks' registrations (static
// initialisers, run when the library is opened) only fill this library's own list.
#include <utility>
#include <vector>

#include "framework/plugin_abi.h"
#include "framework/registry.h"

// The plugin tests build one library as if for blocksim 0.1 (tests/plugins/); nothing
// else defines this.
#ifdef BLOCKSIM_PLUGIN_TEST_AS_VERSION_0_1
#define BLOCKSIM_PLUGIN_ABI_TAG_VALUE "blocksim 0.1; " BLOCKSIM_ABI_COMPILER "; " BLOCKSIM_ABI_STDLIB
#else
#define BLOCKSIM_PLUGIN_ABI_TAG_VALUE BLOCKSIM_ABI_TAG
#endif

namespace blocksim::detail {

std::vector<BlockType>& plugin_pending_types() {
  static std::vector<BlockType> types;
  return types;
}

}  // namespace blocksim::detail

extern "C" {

__attribute__((visibility("default"))) extern const char blocksim_plugin_abi_tag[];
const char blocksim_plugin_abi_tag[] = BLOCKSIM_PLUGIN_ABI_TAG_VALUE;

__attribute__((visibility("default"))) void blocksim_plugin_register(blocksim::BlockTypeSink& sink) {
  auto& pending = blocksim::detail::plugin_pending_types();
  for (auto& type : pending) sink.add(std::move(type));
  pending.clear();
}

}  // extern "C"
