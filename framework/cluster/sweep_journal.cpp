#include "framework/cluster/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "framework/error.h"

namespace blocksim::cluster {

namespace {

constexpr const char* kMagic = "blocksim-sweep-journal 1";

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex64(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016" PRIx64, v);
  return b;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out;
}

std::optional<std::string> unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    if (++i == s.size()) return std::nullopt;
    char c = s[i];
    out += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts{""};
  for (char c : s) {
    if (c == sep) parts.emplace_back();
    else parts.back().push_back(c);
  }
  return parts;
}

template <class T>
bool parse_number(const std::string& s, T& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_same_v<T, double>) out = std::strtod(s.c_str(), &end);
  else out = static_cast<T>(std::strtoll(s.c_str(), &end, 10));
  return errno == 0 && end == s.c_str() + s.size();
}

std::string header(const std::string& identity, size_t runs) {
  return std::string(kMagic) + " " + identity + " " + std::to_string(runs) + "\n";
}

}  // namespace

std::string journal_identity(const std::string& description) { return hex64(fnv1a(description)); }

std::string journal_line(const SweepRow& row) {
  std::string metrics = std::to_string(row.metrics.size());
  for (const auto& m : row.metrics) metrics += "," + (m ? exact(*m) : std::string());
  const SolverStats& s = row.stats;
  std::string stats;
  for (long v : {s.steps, s.rhs_evals, s.jac_evals, s.error_test_failures, s.nonlinear_failures, s.restarts,
                 s.root_evals})
    stats += (stats.empty() ? "" : ",") + std::to_string(v);
  std::string body = std::to_string(row.run.index) + "\t" + escape(row.status) + "\t" + escape(row.message) + "\t" +
                     metrics + "\t" + stats;
  return body + "\t" + hex64(fnv1a(body)) + "\n";
}

std::optional<SweepRow> parse_journal_line(const std::string& line) {
  size_t tab = line.rfind('\t');
  if (tab == std::string::npos || line.substr(tab + 1) != hex64(fnv1a(line.substr(0, tab)))) return std::nullopt;
  std::vector<std::string> f = split(line.substr(0, tab), '\t');
  if (f.size() != 5) return std::nullopt;
  SweepRow row;
  auto status = unescape(f[1]), message = unescape(f[2]);
  if (!parse_number(f[0], row.run.index) || !status || !message) return std::nullopt;
  row.status = *status;
  row.message = *message;
  std::vector<std::string> m = split(f[3], ',');
  size_t n = 0;
  if (!parse_number(m[0], n) || m.size() != n + 1) return std::nullopt;
  for (size_t k = 1; k <= n; ++k) {
    double v = 0;
    if (m[k].empty()) row.metrics.emplace_back(std::nullopt);
    else if (parse_number(m[k], v)) row.metrics.emplace_back(v);
    else return std::nullopt;
  }
  std::vector<std::string> st = split(f[4], ',');
  SolverStats& s = row.stats;
  long* fields[] = {&s.steps, &s.rhs_evals, &s.jac_evals, &s.error_test_failures, &s.nonlinear_failures,
                    &s.restarts, &s.root_evals};
  if (st.size() != std::size(fields)) return std::nullopt;
  for (size_t k = 0; k < st.size(); ++k)
    if (!parse_number(st[k], *fields[k])) return std::nullopt;
  return row;
}

JournalContents read_journal(const std::string& path, const std::string& identity, size_t runs) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  JournalContents c;
  size_t end = text.find('\n');
  if (end == std::string::npos) {  // not even a whole header: nothing was journalled
    c.torn_tail = !text.empty();
    return c;
  }
  if (text.substr(0, end + 1) != header(identity, runs))
    throw InputError(path + ":1: error: the journal is of another sweep (other diagram, parameters, plan or "
                     "options); run without --resume to start over, or give its own --journal");
  size_t at = end + 1;
  c.valid_bytes = at;
  for (int line_number = 2; at < text.size(); ++line_number) {
    end = text.find('\n', at);
    std::optional<SweepRow> row;
    if (end != std::string::npos) row = parse_journal_line(text.substr(at, end - at));
    if (row && row->run.index < runs) {
      c.rows.emplace(row->run.index, std::move(*row));
      at = end + 1;
      c.valid_bytes = at;
      continue;
    }
    if (end == std::string::npos || end + 1 == text.size()) {  // the last line, torn by a kill
      c.torn_tail = true;
      break;
    }
    throw InputError(path + ":" + std::to_string(line_number) +
                     ": error: the journal is corrupt here (a bad line before its last)");
  }
  return c;
}

JournalWriter::JournalWriter(const std::string& path, const std::string& identity, size_t runs,
                             const JournalContents* resume)
    : path_(path) {
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
  bool continuing = resume && resume->valid_bytes > 0;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | (continuing ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) throw IoError("cannot write the journal " + path + ": " + std::strerror(errno));
  if (continuing) {
    if (::ftruncate(fd_, static_cast<off_t>(resume->valid_bytes)) != 0 ||
        ::lseek(fd_, 0, SEEK_END) < 0)
      throw IoError("cannot continue the journal " + path + ": " + std::strerror(errno));
  } else {
    write_all(header(identity, runs));
  }
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::write_all(const std::string& text) {
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError("cannot write the journal " + path_ + ": " + std::strerror(errno));
    p += n;
    left -= static_cast<size_t>(n);
  }
}

void JournalWriter::append(const std::string& line) {
  write_all(line);
  auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                 std::chrono::steady_clock::now().time_since_epoch()).count();
  if (now - last_sync_ns_ > 1'000'000'000) {
    ::fdatasync(fd_);
    last_sync_ns_ = now;
  }
}

void JournalWriter::close() {
  if (fd_ < 0) return;
  ::fdatasync(fd_);
  ::close(fd_);
  fd_ = -1;
}

void JournalWriter::remove() {
  close();
  std::filesystem::remove(path_);
}

}  // namespace blocksim::cluster
