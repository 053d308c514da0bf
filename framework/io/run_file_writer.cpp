#include "framework/io/run_file_writer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <mutex>

#include "framework/io/csv_row_writer.h"
#include "framework/io/hdf5_row_writer.h"
#include "framework/io/mat_row_writer.h"

namespace blocksim {
namespace {

class CsvFileWriter : public RunFileWriter {
 public:
  CsvFileWriter(std::ostream& out, bool units_row) : csv_(out, units_row) {}
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override {
    csv_.begin(columns, units);
  }
  void write(const double* rows, std::size_t count) override { csv_.write(rows, count); }
  void close(const FileAttributes&) override { csv_.flush(); }

 private:
  CsvRowWriter csv_;
};

// Debian's libhdf5 is built without thread safety, and matio's v7.3 goes through
// it: one binary file is written at a time (sweeps keep runs from several threads).
std::mutex& hdf5_lock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

RunFileFormat run_file_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".h5" || ext == ".hdf5") return RunFileFormat::Hdf5;
  if (ext == ".mat") return RunFileFormat::Mat;
  return RunFileFormat::Csv;
}

AtomicFile::Writer atomic_writer_for(RunFileFormat format) {
  return format == RunFileFormat::Csv ? AtomicFile::Writer::Stream : AtomicFile::Writer::Library;
}

std::unique_ptr<RunFileWriter> make_run_file_writer(RunFileFormat format, AtomicFile& file,
                                                    const RunFileOptions& options) {
  switch (format) {
    case RunFileFormat::Hdf5: return make_hdf5_row_writer(file.temporary_path());
    case RunFileFormat::Mat: return make_mat_row_writer(file.temporary_path(), options.expected_rows);
    case RunFileFormat::Csv: break;
  }
  return std::make_unique<CsvFileWriter>(file.stream(), options.units_row);
}

void write_run_file(const std::string& path, const SimulationResult& result, const std::vector<std::string>& units,
                    const FileAttributes& attributes, const RunFileOptions& options) {
  const RunFileFormat format = run_file_format(path);
  AtomicFile file(path, atomic_writer_for(format));
  RunFileOptions sized = options;
  sized.expected_rows = result.rows();
  std::unique_lock<std::mutex> one_at_a_time(hdf5_lock(), std::defer_lock);
  if (format != RunFileFormat::Csv) one_at_a_time.lock();
  std::unique_ptr<RunFileWriter> writer = make_run_file_writer(format, file, sized);
  writer->begin(result.columns, units);
  writer->write(result.values.data(), result.columns.empty() ? 0 : result.values.size() / result.columns.size());
  writer->close(attributes);
  writer.reset();
  file.commit();
}

}  // namespace blocksim
