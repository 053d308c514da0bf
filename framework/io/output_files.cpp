#include "framework/io/output_files.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "framework/error.h"
#include "framework/io/csv_row_writer.h"

namespace blocksim {

namespace fs = std::filesystem;

namespace {

std::string kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw IoError("cannot write '" + path + "': " + why);
}

}  // namespace

std::string checked_output_target(const std::string& path) {
  if (path.empty()) refuse(path, "empty path");
  std::error_code ec;
  // Links are followed (documented above): the target is what the last link names.
  fs::path target = fs::path(path);
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    if (hops > 40) refuse(path, "too many levels of symbolic links");
    fs::path next = fs::read_symlink(target, ec);
    if (ec) refuse(path, "cannot read the symbolic link: " + ec.message());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const fs::file_status st = fs::status(target, ec);
  if (st.type() == fs::file_type::not_found) return target.string();
  if (ec) refuse(path, ec.message());
  if (st.type() != fs::file_type::regular) refuse(path, "it is " + kind_of(st.type()) + "; only a regular file is replaced");
  // The permission bits as well as access(): root may write anything, but a file
  // made read-only says it is not to be replaced.
  constexpr fs::perms any_write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  if ((st.permissions() & any_write) == fs::perms::none || ::access(target.c_str(), W_OK) != 0)
    refuse(path, "the file is read-only");
  return target.string();
}

AtomicFile::AtomicFile(std::string path, Writer writer) : path_(std::move(path)), target_(checked_output_target(path_)) {
  fs::path p(target_);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  if (ec) refuse(path_, "cannot create its folder: " + ec.message());
  temp_ = target_ + ".tmp." + std::to_string(::getpid());
  if (writer == Writer::Library) {
    // The library creates the file; a stale one of a dead process with our pid goes.
    fs::remove(temp_, ec);
    return;
  }
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) refuse(path_, std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    fs::remove(temp_, ignored);
  }
}

void AtomicFile::finish() {
  if (finished_) return;
  if (!out_.is_open()) {  // a library wrote and closed the file
    finished_ = true;
    return;
  }
  out_.flush();
  bool ok = static_cast<bool>(out_);
  out_.close();
  ok = ok && !out_.fail();
  if (!ok) throw IoError("error while writing '" + path_ + "' (is the disk full?)");
  finished_ = true;
}

void AtomicFile::publish() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw IoError("cannot rename onto '" + path_ + "': " + ec.message());
  committed_ = true;
}

void OutputSet::check_distinct(const std::string& path, const std::string& target) const {
  std::error_code ec;
  const fs::path mine = fs::weakly_canonical(target, ec);
  auto same = [&](const std::string& other) { return fs::weakly_canonical(other, ec) == mine; };
  bool taken = std::any_of(claimed_.begin(), claimed_.end(), same);
  for (const auto& f : files_) taken = taken || same(f->target());
  if (taken) throw InputError("two outputs share the path '" + path + "': give each its own file");
}

AtomicFile& OutputSet::add(const std::string& path, AtomicFile::Writer writer) {
  check_distinct(path, checked_output_target(path));
  files_.push_back(std::make_unique<AtomicFile>(path, writer));
  return *files_.back();
}

std::string OutputSet::claim(const std::string& path) {
  std::string target = checked_output_target(path);
  check_distinct(path, target);
  claimed_.push_back(target);
  return target;
}

void OutputSet::commit() {
  for (auto& f : files_) f->finish();  // every file complete before any is renamed
  for (auto& f : files_) f->publish();
}

void write_csv(const std::string& path, const SimulationResult& result) {
  AtomicFile file(path);
  write_csv(file.stream(), result);
  file.commit();
}

void write_csv(std::ostream& out, const SimulationResult& result) {
  CsvRowWriter writer(out);
  writer.begin(result.columns, {});
  writer.write(result.values.data(), result.columns.empty() ? 0 : result.values.size() / result.columns.size());
  writer.flush();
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
  write_events_csv(file.stream(), result);
  file.commit();
}

void write_events_csv(std::ostream& out, const SimulationResult& result) {
  out << "time,block,surface,direction\n";
  char buffer[32];
  for (const auto& e : result.events) {
    std::snprintf(buffer, sizeof buffer, "%.17g", e.time);
    out << buffer << ',' << csv_field(e.block) << ',' << csv_field(e.surface) << ','
        << (e.direction > 0 ? "rising" : "falling") << '\n';
  }
}

}  // namespace blocksim
