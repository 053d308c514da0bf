#include "blocks/sources/from_file.h"

#include <sstream>

#include "blocks/tables/csv_file.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void FromFile::declare_params(ParamSchema& s) {
  s.text("file", std::nullopt, "CSV file with a header row (relative to the diagram)", checks::not_empty())
      .file_path()
      .text("time_column", "time", "name of the time column [s]")
      .text("columns", "", "comma-separated names of the signals to output (empty: all but the time)")
      .text("interpolation", "linear", "between samples: linear or hold", checks::one_of({"linear", "hold"}))
      .text("extrapolation", "hold", "beyond the recorded times: hold, zero or linear",
            checks::one_of({"hold", "zero", "linear"}));
}

namespace {

std::vector<std::string> names_in(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const auto l = name.find_first_not_of(" \t"), r = name.find_last_not_of(" \t");
    if (l != std::string::npos) names.push_back(name.substr(l, r - l + 1));
  }
  return names;
}

}  // namespace

FromFile::FromFile(const Params& p) {
  const CsvFile f = read_csv_file(p.text("file"), "file", 2);
  const size_t time = f.column_index(p.text("time_column"), "time_column");
  std::vector<std::string> wanted = names_in(p.text("columns"));
  if (wanted.empty())
    for (size_t c = 0; c < f.names.size(); ++c)
      if (c != time) wanted.push_back(f.names[c]);
  if (wanted.empty())
    throw ParamError("columns", "parameter 'columns': '" + f.path + "' has no column besides the time");
  std::vector<std::vector<double>> values;
  for (const auto& name : wanted) values.push_back(f.column(name, "columns"));
  const Interpolation how = p.text("interpolation") == "hold" ? Interpolation::Hold : Interpolation::Linear;
  series_ = std::make_unique<TimeSeries>(f.columns[time], std::move(values), how, "file");
  const std::string& beyond = p.text("extrapolation");
  beyond_ = beyond == "zero" ? Beyond::Zero : beyond == "linear" ? Beyond::Linear : Beyond::Hold;
  y_ = declare_output("y", static_cast<int>(series_->signals()), Depends::none());
}

double FromFile::value(size_t signal, double t) const {
  const double first = series_->first_time(), last = series_->last_time();
  if (t >= first && t <= last) return series_->value(signal, t);
  if (beyond_ == Beyond::Zero) return 0.0;
  const double end = t < first ? first : last;
  const double v = series_->value(signal, end);
  if (beyond_ == Beyond::Hold) return v;
  // The end segment's slope: just inside the data.
  const double slope = series_->slope(signal, t < first ? first : std::nextafter(last, first));
  return v + slope * (t - end);
}

void FromFile::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  for (size_t s = 0; s < y.size(); ++s) y[s] = value(s, c.time());
}

void FromFile::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  series_->breaks(t0, t_end, times);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::FromFile, "FromFile", "sources",
                        "signals from a CSV file, by column name; linear or hold, with the file's edges as solver stops")
