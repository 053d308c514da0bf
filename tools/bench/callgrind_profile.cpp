#include "tools/bench/callgrind_profile.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string>

namespace blocksim::bench {
namespace {

// A C++ needle (with "::" or '(') matches every function whose name contains it
// (C++ names come with their namespaces and argument lists); any other needle is a C
// function's whole name.
bool matches(const std::string& name, std::string_view needle) {
  const bool cpp = needle.find("::") != std::string_view::npos || needle.find('(') != std::string_view::npos;
  return cpp ? name.find(needle) != std::string::npos : name == needle;
}

long long to_count(std::string digits) {
  std::erase(digits, ',');
  return std::stoll(digits);
}

// "file:function (12x) [lib]" -> "function". The file part has no colon; the
// function's own "::" come after it.
std::string function_of(std::string text) {
  if (const size_t lib = text.rfind(" ["); lib != std::string::npos && text.back() == ']') text.resize(lib);
  static const std::regex calls(R"( \([\d,]+x\)$)");
  text = std::regex_replace(text, calls, "");
  const size_t colon = text.find(':');
  return colon == std::string::npos ? text : text.substr(colon + 1);
}

std::string run_and_read(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  std::array<char, 65536> buffer{};
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0;) out.append(buffer.data(), n);
  if (pclose(pipe.release()) != 0) throw std::runtime_error("failed: " + command);
  return out;
}

}  // namespace

CallgrindProfile CallgrindProfile::parse(std::string_view text) {
  // A function's block: its callers ("<"), then the function itself ("*"), each with
  // its inclusive cost; blocks are separated by blank lines.
  static const std::regex line(R"(^\s*([\d,]+) \(\s*[\d.]+%\)\s+([<*>])\s+(.*)$)");
  CallgrindProfile p;
  std::vector<std::pair<std::string, long long>> callers;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string row(text.substr(start, end - start));
    start = end + 1;
    std::smatch m;
    if (!std::regex_match(row, m, line)) {
      callers.clear();
      continue;
    }
    const long long cost = to_count(m[1]);
    const std::string name = function_of(m[3]);
    if (m[2] == "<") {
      callers.emplace_back(name, cost);
    } else if (m[2] == "*") {
      p.inclusive_[name] += cost;
      for (const auto& [caller, c] : callers) p.edges_[{caller, name}] += c;
      callers.clear();
    }
  }
  return p;
}

CallgrindProfile CallgrindProfile::measure(const std::string& command, const std::string& out_file) {
  const std::string run = "valgrind --tool=callgrind --callgrind-out-file=" + out_file + " " + command +
                          " >/dev/null 2>&1";
  if (std::system(run.c_str()) != 0) throw std::runtime_error("failed under callgrind: " + command);
  CallgrindProfile p =
      parse(run_and_read("callgrind_annotate --inclusive=yes --tree=caller --threshold=100 " + out_file));
  std::remove(out_file.c_str());
  if (p.empty()) throw std::runtime_error("callgrind_annotate printed no function for " + out_file);
  return p;
}

long long CallgrindProfile::inclusive(std::string_view needle) const {
  long long sum = 0;
  for (const auto& [name, cost] : inclusive_)
    if (matches(name, needle)) sum += cost;
  return sum;
}

long long CallgrindProfile::calls(std::string_view caller, std::string_view callee) const {
  long long sum = 0;
  for (const auto& [edge, cost] : edges_)
    if (matches(edge.first, caller) && matches(edge.second, callee)) sum += cost;
  return sum;
}

SolveBreakdown breakdown(const CallgrindProfile& p, const SolveSymbols& s, int solves) {
  // CVODE's own functions (static in a stripped library) show as addresses, so its
  // core is what CVode, CVodeInit and CVodeReInit cost besides the callbacks they
  // make and the interpolations they do.
  const auto incl = [&](std::string_view f) { return f.empty() ? 0.0 : static_cast<double>(p.inclusive(f)); };
  SolveBreakdown b;
  b.total = incl(s.solve);
  double jacobian_rhs = 0;  // CVODE's difference quotients call the rhs callback
  for (const std::string& j : s.jacobians) {
    b.jacobian += incl(j);
    jacobian_rhs += static_cast<double>(p.calls(j, s.rhs));
  }
  const double rhs_all = incl(s.rhs);
  b.rhs = rhs_all - jacobian_rhs;
  b.surfaces = incl(s.surfaces);
  b.interpolation = incl("CVodeGetDky");
  const double our_interpolation = static_cast<double>(p.calls(s.ours, "CVodeGetDky"));
  b.rows = incl(s.rows);
  const double cvode_all = incl("CVode") + incl("CVodeReInit") + incl("CVodeInit");
  b.cvode = cvode_all - rhs_all - incl(s.surfaces_callback) - (b.interpolation - our_interpolation) -
            (b.jacobian - jacobian_rhs);
  b.rest = b.total - b.rhs - b.surfaces - b.interpolation - b.rows - b.jacobian - b.cvode;
  for (double* v : {&b.total, &b.rhs, &b.surfaces, &b.interpolation, &b.rows, &b.jacobian, &b.cvode, &b.rest})
    *v /= solves;
  return b;
}

}  // namespace blocksim::bench
