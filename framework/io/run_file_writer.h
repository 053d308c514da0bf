// The file a run's rows stream into, picked by the output's extension: CSV (the
// default, framework/io/csv_row_writer.h), HDF5 (.h5, .hdf5: hdf5_row_writer.h) or
// MATLAB (.mat: mat_row_writer.h). Each writes the temporary file of an AtomicFile
// (framework/io/output_files.h) while the run goes; close() completes it with the
// run's summary, and the AtomicFile's commit then renames it into place. A writer
// destroyed without close() leaves a temporary file the AtomicFile removes.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/io/output_files.h"
#include "framework/simulation/row_sink.h"

namespace blocksim {

enum class RunFileFormat { Csv, Hdf5, Mat };

// .h5 / .hdf5 -> Hdf5, .mat -> Mat, anything else -> Csv (case-insensitive).
RunFileFormat run_file_format(const std::string& path);
// How the format's file gets written into its AtomicFile.
AtomicFile::Writer atomic_writer_for(RunFileFormat format);

// Text attributes a binary file carries about its run ("summary": the JSON summary).
using FileAttributes = std::vector<std::pair<std::string, std::string>>;

struct RunFileOptions {
  bool units_row = false;        // CSV: a second header line with the units
  std::size_t expected_rows = 0; // MAT: rows the run will give at most (picks the MAT version)
};

class RunFileWriter : public RowSink {
 public:
  // Completes the file (CSV has no room for attributes: they go in --json). Throws IoError.
  virtual void close(const FileAttributes& attributes) = 0;
};

// A writer of `format` into `file`'s temporary file. Throws IoError.
std::unique_ptr<RunFileWriter> make_run_file_writer(RunFileFormat format, AtomicFile& file,
                                                    const RunFileOptions& options = {});

// A finished result (a sweep's kept run) written whole to `path`, atomically.
void write_run_file(const std::string& path, const SimulationResult& result, const std::vector<std::string>& units,
                    const FileAttributes& attributes, const RunFileOptions& options = {});

}  // namespace blocksim
