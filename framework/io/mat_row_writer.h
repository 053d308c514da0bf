// A run's rows as a MATLAB file (Debian's matio 1.5.23): one double column vector
// per logged column (named after it, made a valid MATLAB name: other characters
// become '_', a leading digit or '_' gets "v_" before it), a struct `units` with a
// field per column holding its unit, and a char variable per file attribute
// (`summary`: the run's JSON summary).
//
// Which MAT version: scipy.io.loadmat and Octave read v5, but matio cannot stream
// v5 (a variable is written whole, with its size first), while v7.3 (HDF5 inside)
// takes Mat_VarWriteAppend. So a run whose rows fit in kMaxMatV5Bytes of doubles is
// gathered and written as compressed v5 on close, and a longer one is streamed as
// v7.3 (MATLAB loads both; in Python, h5py reads v7.3, with the vectors as 1 x N).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "framework/io/run_file_writer.h"

namespace blocksim {

inline constexpr std::size_t kMaxMatV5Bytes = std::size_t{32} << 20;

// `expected_rows`: the most rows the run can give (its output times). The writer comes
// from the module "mat" (framework/io/mat/, framework/module.h), loaded at the first
// call. Throws IoError (ModuleUnavailable when the module cannot be loaded).
std::unique_ptr<RunFileWriter> make_mat_row_writer(const std::string& path, std::size_t expected_rows);

// The module's table. A MATLAB variable is named after its column ("plant/x" ->
// "plant_x", "2x" -> "v_2x").
struct MatWriterModule {
  std::unique_ptr<RunFileWriter> (*open)(const std::string& path, std::size_t expected_rows);
};

}  // namespace blocksim
