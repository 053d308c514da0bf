#include "blocks/tables/csv_file.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "framework/error.h"
#include "framework/near_names.h"

namespace blocksim::blocks {
namespace {

std::string trimmed(const std::string& s) {
  const auto l = s.find_first_not_of(" \t\r\"");
  if (l == std::string::npos) return "";
  const auto r = s.find_last_not_of(" \t\r\"");
  return s.substr(l, r - l + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool skipped(const std::string& line) {
  const std::string t = trimmed(line);
  return t.empty() || t[0] == '#';
}

double number(const std::string& cell, const std::string& where, const std::string& param) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || errno == ERANGE)
    throw ParamError(param, "parameter '" + param + "': " + where + ": '" + cell + "' is not a number");
  return v;
}

}  // namespace

size_t CsvFile::column_index(const std::string& name, const std::string& param) const {
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return c;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const std::vector<std::string> near = near_names(name, names);
  throw ParamError(param, "parameter '" + param + "': no column '" + name + "' in " + path +
                              (near.empty() ? "" : " (did you mean " + quoted_list(near) + "?)") +
                              "; columns: " + list);
}

CsvFile read_csv_file(const std::string& path, const std::string& param, size_t min_rows) {
  std::ifstream in(path);
  if (!in) throw ParamError(param, "parameter '" + param + "': cannot open '" + path + "'");
  CsvFile f;
  f.path = path;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (skipped(line)) continue;
    std::vector<std::string> row = cells(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (f.names.empty()) {
      f.names = row;
      f.columns.assign(row.size(), {});
      continue;
    }
    if (row.size() != f.names.size())
      throw ParamError(param, "parameter '" + param + "': " + where + ": " + std::to_string(row.size()) +
                                  " cells, the header has " + std::to_string(f.names.size()));
    for (size_t c = 0; c < row.size(); ++c) f.columns[c].push_back(number(row[c], where, param));
  }
  if (f.names.empty() || f.rows() < min_rows)
    throw ParamError(param, "parameter '" + param + "': '" + path + "' has " + std::to_string(f.rows()) +
                                " data rows, needs at least " + std::to_string(min_rows));
  return f;
}

}  // namespace blocksim::blocks
