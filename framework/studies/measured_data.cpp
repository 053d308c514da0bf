#include "framework/studies/measured_data.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/io/parameter_file.h"
#include "framework/text.h"

namespace blocksim {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  size_t from = 0;
  for (size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
    fields.push_back(trim(line.substr(from, comma - from)));
  fields.push_back(trim(line.substr(from)));
  return fields;
}

std::string unquoted(std::string name) {
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = trim(name.substr(1, name.size() - 2));
  return name;
}

bool parse_double(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

bool skipped(const std::string& line) { return trim(line).empty() || trim(line).front() == '#'; }

}  // namespace

MeasuredData MeasuredData::read(const std::string& path, const std::string& time_column) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot read the data file");
  MeasuredData d;
  d.file_ = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line) && (++number, skipped(line))) {
  }
  if (!in && line.empty()) throw InputError(SourceLocation{path, 0}, "empty data file (expected a header line)");
  for (const auto& name : split_fields(line)) d.columns_.push_back(unquoted(name));
  for (size_t i = 0; i < d.columns_.size(); ++i) {
    if (d.columns_[i].empty()) throw InputError(SourceLocation{path, number}, "column " + std::to_string(i + 1) + " has no name");
    for (size_t j = 0; j < i; ++j)
      if (d.columns_[j] == d.columns_[i])
        throw InputError(SourceLocation{path, number}, "column '" + d.columns_[i] + "' appears twice");
  }
  auto time = std::find(d.columns_.begin(), d.columns_.end(), time_column);
  if (time == d.columns_.end())
    throw InputError(SourceLocation{path, number}, "no time column '" + time_column + "' (columns: " +
                                                       join(d.columns_) + ")");
  d.time_index_ = static_cast<size_t>(time - d.columns_.begin());
  d.values_.resize(d.columns_.size());
  while (std::getline(in, line)) {
    ++number;
    if (skipped(line)) continue;
    std::vector<std::string> fields = split_fields(line);
    if (fields.size() != d.columns_.size())
      throw InputError(SourceLocation{path, number}, std::to_string(fields.size()) + " values, expected " +
                                                         std::to_string(d.columns_.size()) + " (" +
                                                         join(d.columns_) + ")");
    for (size_t i = 0; i < fields.size(); ++i) {
      double v = 0;
      if (!parse_double(fields[i], v))
        throw InputError(SourceLocation{path, number},
                         "column '" + d.columns_[i] + "': '" + fields[i] + "' is not a finite number");
      d.values_[i].push_back(v);
    }
    const auto& t = d.values_[d.time_index_];
    if (t.size() >= 2 && !(t.back() > t[t.size() - 2]))
      throw InputError(SourceLocation{path, number}, "time must increase strictly ('" + time_column + "' " +
                                                         format_number(t.back()) + " after " +
                                                         format_number(t[t.size() - 2]) + ")");
  }
  if (d.values_[d.time_index_].empty()) throw InputError(SourceLocation{path, number}, "no data rows");
  return d;
}

bool MeasuredData::has_column(const std::string& name) const {
  return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
}

const std::vector<double>& MeasuredData::column(const std::string& name) const {
  auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) {
    std::vector<std::string> near = near_names(name, columns_);
    throw InputError(SourceLocation{file_, 0}, "no column '" + name + "' (columns: " + join(columns_) + ")" +
                                                   (near.empty() ? "" : "; did you mean " + quoted_list(near) + "?"));
  }
  return values_[static_cast<size_t>(it - columns_.begin())];
}

std::vector<double> interpolate_linear(std::span<const double> t, std::span<const double> y,
                                       std::span<const double> at) {
  if (t.empty() || t.size() != y.size()) throw std::invalid_argument("interpolate_linear: t and y must be non-empty and of one length");
  std::vector<double> out;
  out.reserve(at.size());
  for (double a : at) {
    if (!(a >= t.front() && a <= t.back()))
      throw std::invalid_argument("interpolate_linear: time " + format_number(a) + " outside [" +
                                  format_number(t.front()) + ", " + format_number(t.back()) + "]");
    size_t hi = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), a) - t.begin());
    if (t[hi] == a) {
      out.push_back(y[hi]);
      continue;
    }
    size_t lo = hi - 1;
    double w = (a - t[lo]) / (t[hi] - t[lo]);
    out.push_back(y[lo] + w * (y[hi] - y[lo]));
  }
  return out;
}

}  // namespace blocksim
