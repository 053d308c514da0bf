// The binary run files' writers, from their modules (framework/module.h): a run
// that writes CSV never loads libhdf5 or matio.
#include "framework/io/hdf5_row_writer.h"
#include "framework/io/mat_row_writer.h"
#include "framework/module.h"

namespace blocksim {

std::unique_ptr<RunFileWriter> make_hdf5_row_writer(const std::string& path) {
  return load_module<Hdf5WriterModule>("hdf5", "writing HDF5 files (.h5, .hdf5)").open(path);
}

std::unique_ptr<RunFileWriter> make_mat_row_writer(const std::string& path, std::size_t expected_rows) {
  return load_module<MatWriterModule>("mat", "writing MATLAB files (.mat)").open(path, expected_rows);
}

}  // namespace blocksim
