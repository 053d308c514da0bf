// The journal of a sweep: an append-only file of the runs that finished, one line
// each, so that `sweep --resume` after a crash, a killed job or a lost node runs only
// what is missing and writes the same CSV as an uninterrupted sweep.
//
// Line 1 names the sweep: "blocksim-sweep-journal 1 <identity hash> <runs>". Then a
// line per finished run: index, status, message, metrics, solver statistics, and an
// FNV-1a checksum of the line; numbers are exact (doubles as hexadecimal floats).
// Each line goes to the file in one write() as soon as its run is absorbed, so a
// killed process loses at most the line it was writing; the data is synced to disk
// at most once a second (a lost node loses about a second). A last line without its
// newline or with a wrong checksum is torn: the reader ignores it and the writer cuts
// it off before appending. A bad line before the last is corruption (an error).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "framework/studies/sweep.h"

namespace blocksim::cluster {

// The identity of a sweep (whatever decides its rows), as a short hash for the header.
std::string journal_identity(const std::string& description);

// What a journal holds: the rows by run index (run values left empty: the plan has
// them), and where its valid part ends.
struct JournalContents {
  std::map<size_t, SweepRow> rows;
  std::uintmax_t valid_bytes = 0;
  bool torn_tail = false;
};

// Reads `path`. InputError when it is of another sweep (identity or run count) or
// corrupt before its last line.
JournalContents read_journal(const std::string& path, const std::string& identity, size_t runs);

class JournalWriter {
 public:
  // Starts a new journal (replacing one), or, with `resume`, continues `contents`'
  // file after its valid part. Throws IoError when it cannot be written.
  JournalWriter(const std::string& path, const std::string& identity, size_t runs,
                const JournalContents* resume = nullptr);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void append(const std::string& line);  // one write() of one journal_line()
  void close();                      // synced and closed
  void remove();                     // closed and deleted (the sweep's CSV is written)

 private:
  void write_all(const std::string& text);
  std::string path_;
  int fd_ = -1;
  std::int64_t last_sync_ns_ = 0;
};

// The journal's line for a row, and back (nullopt for a torn or corrupt line).
std::string journal_line(const SweepRow& row);
std::optional<SweepRow> parse_journal_line(const std::string& line);

}  // namespace blocksim::cluster
