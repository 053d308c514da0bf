// blocksim's optional back-ends, loaded when they are used ("modules"): the HDF5 and
// MAT writers, Graphviz drawing, Ceres' least squares, Open MPI, the editor's HTTP
// server. Each is a shared module, <module directory>/blocksim_<name>.so, linked
// against its library (libhdf5, libgvc, Ceres, ...), so a program that never writes
// an .h5 file or fits a model never loads those libraries and their dependencies:
// `blocksim run` of a CSV maps about a third of the shared libraries it did
// (docs/performance.md, third pass).
//
// A module is one typed table: the layer that needs the back-end declares a struct
// of function pointers (framework/io/hdf5_row_writer.h's Hdf5WriterModule, ...), the
// module defines one instance with BLOCKSIM_DEFINE_MODULE (module_entry.h), and
// load_module<Table>() returns it. The module carries the ABI tag of block libraries (plugin_abi.h),
// checked before its table is used.
//
// The module directory: $BLOCKSIM_MODULE_DIR when set, otherwise "blocksim" next to
// libblocksim_api.so (build/lib/blocksim in the build tree, <prefix>/lib/blocksim once
// installed), so a moved installation finds its modules.
#pragma once

#include <string>

#include "framework/error.h"

namespace blocksim {

inline constexpr const char* kModuleDirVariable = "BLOCKSIM_MODULE_DIR";

// A back-end that cannot be loaded (its file missing, not loadable, another build's
// or another module's): exit 4, like any missing external tool. The message names
// the file and what it was needed for; the CLI adds the command.
class ModuleUnavailable : public IoError {
 public:
  using IoError::IoError;
};

std::string module_directory();
std::string module_file(const std::string& name);  // module_directory()/blocksim_<name>.so

enum class ModuleSymbols {
  Local,   // RTLD_LOCAL: the module's libraries stay out of the global scope
  Global,  // RTLD_GLOBAL: for libraries whose own plugins need their symbols (Open MPI's components)
};

// Opens module `name` (once: later calls return the same table; thread-safe) and
// returns the table its entry point blocksim_module_<name> gives. `purpose` says what
// asked for it ("writing run.h5"). Throws ModuleUnavailable.
const void* load_module_table(const std::string& name, const std::string& purpose,
                              ModuleSymbols symbols = ModuleSymbols::Local);

template <class Table>
const Table& load_module(const std::string& name, const std::string& purpose,
                         ModuleSymbols symbols = ModuleSymbols::Local) {
  return *static_cast<const Table*>(load_module_table(name, purpose, symbols));
}

}  // namespace blocksim
