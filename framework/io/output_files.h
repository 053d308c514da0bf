// Files written so that a failure never leaves a half-written file that looks
// complete: everything goes to a temporary name beside the target and is renamed
// into place on commit; an uncommitted file is removed.
//
// What may be replaced: only a regular file that is writable (a write permission bit
// set, and writable by this process). A device (/dev/null, /dev/full), a directory,
// a FIFO, a socket or a read-only file is refused with IoError (exit 4) before
// anything is written. A symbolic link is followed: the file it points to is
// replaced and the link stays (the same rules apply to that file).
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "framework/simulation/result.h"

namespace blocksim {

// The file a write to `path` would replace (symbolic links followed), after checking
// that it may be replaced; IoError naming the path and why not otherwise.
std::string checked_output_target(const std::string& path);

class AtomicFile {
 public:
  // How the temporary file gets written: through stream(), or by a library that
  // opens temporary_path() itself (HDF5, matio); either way it is renamed on publish
  // and removed when not committed.
  enum class Writer { Stream, Library };
  // Checks the target; creates missing parent directories.
  explicit AtomicFile(std::string path, Writer writer = Writer::Stream);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& temporary_path() const { return temp_; }
  const std::string& target() const { return target_; }
  void finish();   // flushes and closes; IoError when writing failed (a full disk)
  void publish();  // renames onto the target; IoError when that failed
  void commit() { finish(), publish(); }

 private:
  std::string path_, target_, temp_;
  std::ofstream out_;
  bool finished_ = false, committed_ = false;
};

// The outputs of one command, committed together: commit() renames them only after
// every one was written completely, so a failure (a full disk, an error while
// writing the last) leaves none of them. Two outputs may not share a path.
class OutputSet {
 public:
  // InputError (exit 2) for a path already in the set (after following links);
  // IoError for one that may not be replaced.
  AtomicFile& add(const std::string& path, AtomicFile::Writer writer = AtomicFile::Writer::Stream);
  // An output another writer renames into place itself (a plot): checked as add()
  // does; returns the file to write (links followed).
  std::string claim(const std::string& path);
  void commit();

 private:
  void check_distinct(const std::string& path, const std::string& target) const;
  std::vector<std::unique_ptr<AtomicFile>> files_;
  std::vector<std::string> claimed_;
};

// CSV of a result's rows, as CsvRowWriter (framework/io/csv_row_writer.h) streams them.
void write_csv(std::ostream& out, const SimulationResult& result);
void write_csv(const std::string& path, const SimulationResult& result);

// The event log as CSV: header "time,block,surface,direction", one row per located
// zero crossing, direction "rising" or "falling", time to 17 significant digits.
void write_events_csv(std::ostream& out, const SimulationResult& result);
void write_events_csv(const std::string& path, const SimulationResult& result);

}  // namespace blocksim
