// Files written so that a failure never leaves a half-written file that looks
// complete: everything goes to a temporary name beside the target and is renamed
// into place on commit; an uncommitted file is removed.
#pragma once

#include <fstream>
#include <string>

#include "framework/simulation/result.h"

namespace blocksim {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // creates missing parent directories
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // throws IoError when writing or renaming failed (the constructor too)

 private:
  std::string path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// CSV: header "time,col,...", one row per sample, each value in the shortest text
// that reads back as the same double (std::to_chars).
void write_csv(const std::string& path, const SimulationResult& result);

// The event log as CSV: header "time,block,surface,direction", one row per located
// zero crossing, direction "rising" or "falling", time to 17 significant digits.
void write_events_csv(const std::string& path, const SimulationResult& result);

}  // namespace blocksim
