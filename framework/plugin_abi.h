// The ABI tag of a block library: what must match between blocksim and a library of
// blocks it loads at run time, since they share C++ types (std::string,
// std::function, the Block class) across the library boundary:
//   blocksim major.minor (0.x releases may change Block and the registry at every
//   minor version), the compiler family and major version, and the C++ standard
//   library with its string ABI.
// Both sides compile this header: blocksim into framework/plugin.cpp, a block library
// into cmake/blocksim_plugin_entry.cpp. The loader compares the two strings before it
// lets the library register anything.
#pragma once

#include <cstddef>  // defines _GLIBCXX_RELEASE / _LIBCPP_VERSION

#include "framework/version.h"

#define BLOCKSIM_ABI_STRINGIFY_INNER(x) #x
#define BLOCKSIM_ABI_STRINGIFY(x) BLOCKSIM_ABI_STRINGIFY_INNER(x)

#if defined(__clang__)
#define BLOCKSIM_ABI_COMPILER "clang " BLOCKSIM_ABI_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define BLOCKSIM_ABI_COMPILER "gcc " BLOCKSIM_ABI_STRINGIFY(__GNUC__)
#else
#define BLOCKSIM_ABI_COMPILER "unknown compiler"
#endif

#if defined(_LIBCPP_VERSION)
#define BLOCKSIM_ABI_STDLIB "libc++ " BLOCKSIM_ABI_STRINGIFY(_LIBCPP_VERSION)
#elif defined(_GLIBCXX_RELEASE)
#define BLOCKSIM_ABI_STDLIB \
  "libstdc++ " BLOCKSIM_ABI_STRINGIFY(_GLIBCXX_RELEASE) " cxx11-abi " BLOCKSIM_ABI_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define BLOCKSIM_ABI_STDLIB "unknown standard library"
#endif

// "blocksim 0.2; gcc 12; libstdc++ 12 cxx11-abi 1"
#define BLOCKSIM_ABI_TAG                                                                     \
  "blocksim " BLOCKSIM_ABI_STRINGIFY(BLOCKSIM_VERSION_MAJOR) "." BLOCKSIM_ABI_STRINGIFY( \
      BLOCKSIM_VERSION_MINOR) "; " BLOCKSIM_ABI_COMPILER "; " BLOCKSIM_ABI_STDLIB

// The symbols a block library exports (C linkage, so dlsym finds them by these names).
#define BLOCKSIM_PLUGIN_ABI_TAG_SYMBOL "blocksim_plugin_abi_tag"
#define BLOCKSIM_PLUGIN_REGISTER_SYMBOL "blocksim_plugin_register"
