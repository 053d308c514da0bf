// A run's rows as HDF5 (the C API of Debian's libhdf5): one extendible 1-D dataset
// of doubles per column at the file's root, named after the column ("time", "x",
// ...; a '/' in a name becomes '.', the name itself is then the dataset's "name"
// attribute), each with a "unit" attribute, chunked (65536 values), shuffled and
// deflated (level 1: fast, about half the size of the raw doubles), extended by one
// buffer block of rows at a time. close() adds the file attributes (the run's JSON
// summary) to the root group. h5py: f["x"][:], f["x"].attrs["unit"], f.attrs["summary"].
#pragma once

#include <memory>
#include <string>

#include "framework/io/run_file_writer.h"

namespace blocksim {

// The writer, from the module "hdf5" (framework/io/hdf5/, framework/module.h), loaded
// at the first call. Throws IoError (ModuleUnavailable when the module cannot be loaded).
std::unique_ptr<RunFileWriter> make_hdf5_row_writer(const std::string& path);

// The module's table.
struct Hdf5WriterModule {
  std::unique_ptr<RunFileWriter> (*open)(const std::string& path);
};

}  // namespace blocksim
