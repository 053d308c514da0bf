#include "framework/io/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "framework/error.h"

namespace blocksim {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  fs::path p(path_);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  if (ec) throw IoError("cannot write '" + path_ + "': cannot create its folder: " + ec.message());
  temp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    fs::remove(temp_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw IoError("error while writing '" + path_ + "' (disk full?)");
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw IoError("cannot rename onto '" + path_ + "': " + ec.message());
  committed_ = true;
}

void write_csv(const std::string& path, const SimulationResult& result) {
  AtomicFile file(path);
  std::string text;
  for (size_t c = 0; c < result.columns.size(); ++c) (text += c ? "," : "") += result.columns[c];
  text += '\n';
  const size_t width = result.columns.size();
  // Each value in the shortest text that reads back as the same double (to_chars'
  // round trip: up to 17 significant digits, fewer where they suffice), the whole
  // file built in memory and written at once.
  text.reserve(text.size() + result.values.size() * 24);
  char buffer[32];
  for (size_t r = 0; r < result.rows(); ++r) {
    for (size_t c = 0; c < width; ++c) {
      if (c) text += ',';
      const auto written = std::to_chars(buffer, buffer + sizeof buffer, result.values[r * width + c]);
      text.append(buffer, written.ptr);
    }
    text += '\n';
  }
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

namespace {
// A CSV field: quoted when it holds a comma or a quote (block names come from XML).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void write_events_csv(const std::string& path, const SimulationResult& result) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "time,block,surface,direction\n";
  char buffer[32];
  for (const auto& e : result.events) {
    std::snprintf(buffer, sizeof buffer, "%.17g", e.time);
    out << buffer << ',' << csv_field(e.block) << ',' << csv_field(e.surface) << ','
        << (e.direction > 0 ? "rising" : "falling") << '\n';
  }
  file.commit();
}

}  // namespace blocksim
