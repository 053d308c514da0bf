#include "blocks/tables/lookup_1d.h"

#include <algorithm>

#include "blocks/tables/csv_file.h"
#include "blocks/tables/natural_spline.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Lookup1D::declare_params(ParamSchema& s) {
  s.vector("breakpoints", "-", "0, 1", "input values, strictly increasing (ignored with file)")
      .vector("table", "-", "0, 1", "output at each breakpoint (ignored with file)")
      .text("file", "", "CSV file with the table (relative to the diagram); empty: use the vectors")
      .file_path()
      .text("x_column", "", "the file's breakpoint column (empty: the first)")
      .text("y_column", "", "the file's output column (empty: the second)");
  LookupAxis::declare_method_params(s);
}

namespace {

struct Table1D {
  std::vector<double> x, y;
};

Table1D table_from(const Params& p) {
  if (p.text("file").empty()) return {p.vector("breakpoints"), p.vector("table")};
  const CsvFile f = read_csv_file(p.text("file"), "file", 2);
  if (f.names.size() < 2 && (p.text("x_column").empty() || p.text("y_column").empty()))
    throw ParamError("file", "parameter 'file': '" + f.path + "' needs two columns (breakpoints, table)");
  const size_t xi = p.text("x_column").empty() ? 0 : f.column_index(p.text("x_column"), "x_column");
  const size_t yi = p.text("y_column").empty() ? 1 : f.column_index(p.text("y_column"), "y_column");
  return {f.columns[xi], f.columns[yi]};
}

}  // namespace

Lookup1D::Lookup1D(const Params& p) {
  Table1D t = table_from(p);
  if (t.x.size() != t.y.size())
    throw ParamError("table", "parameter 'table' has " + std::to_string(t.y.size()) + " values for " +
                                  std::to_string(t.x.size()) + " breakpoints; give one per breakpoint");
  axis_ = std::make_unique<LookupAxis>(std::move(t.x), p, "breakpoints");
  y_ = std::move(t.y);
  if (axis_->method() == LookupMethod::Spline) moments_ = natural_spline_moments(axis_->breakpoints(), y_);
  u_ = declare_input("u", 1);
  y_out_ = declare_output("y", 1, Depends::on({u_}));
  const int kinks = static_cast<int>(axis_->kinks().size());
  if (kinks > 0) {
    kink_ = declare_zero_crossing("kink", kinks);
    region_ = declare_mode("region", 0);
  }
  declare_partials();
}

ValueSlope Lookup1D::evaluate(int region, double u) const {
  const Bracket b = axis_->bracket(region, u);
  const size_t i = static_cast<size_t>(b.segment);
  if (axis_->method() == LookupMethod::Spline) {
    ValueSlope s = natural_spline_at(axis_->breakpoints(), y_, moments_, b.segment, b.t);
    return {s.value, s.slope * b.dt_du};
  }
  const double dy = y_[i + 1] - y_[i];
  return {y_[i] + b.t * dy, dy * b.dt_du};
}

void Lookup1D::outputs(const Context& c) const { c.out(y_out_) = evaluate(region(c), c.in(u_)).value; }

void Lookup1D::partials(const Context& c, const Partials& p) const {
  p.dy_du(y_out_, u_) = evaluate(region(c), c.in(u_)).slope;
}

void Lookup1D::zero_crossings(const Context& c) const {
  const std::vector<double>& k = axis_->kinks();
  for (size_t i = 0; i < k.size(); ++i) c.zc(kink_, static_cast<int>(i)) = c.in(u_) - k[i];
}

void Lookup1D::update_modes(const Context& c) const {
  const std::vector<double>& k = axis_->kinks();
  if (k.empty()) return;
  std::vector<int> crossed(k.size());
  for (size_t i = 0; i < k.size(); ++i) crossed[i] = c.crossed(kink_, static_cast<int>(i));
  c.set_mode(region_, axis_->region_of(c.in(u_), crossed, c.mode(region_)));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Lookup1D, "Lookup1D", "tables",
                        "y = f(u) from a 1-D table: linear, nearest or natural spline; clip or extrapolate")
