// Opening a shared library at run time, for the two kinds blocksim loads: block
// libraries (plugin.h) and its own optional back-ends (module.h). Both share C++
// types with blocksim, so both carry the ABI tag of plugin_abi.h.
#pragma once

#include <string>

namespace blocksim {

// dlopen(path, RTLD_NOW | RTLD_LOCAL, or RTLD_GLOBAL when `global`): the handle, or
// nullptr with the dynamic loader's message in `why`.
void* open_shared_library(const std::string& path, bool global, std::string& why);

// The library's ABI tag (the string BLOCKSIM_PLUGIN_ABI_TAG_SYMBOL names), or nullptr
// when it has none.
const char* shared_library_abi_tag(void* handle);

}  // namespace blocksim
