#include "blocks/tables/lookup_2d.h"

#include <cerrno>
#include <cstdlib>

#include "blocks/tables/csv_file.h"
#include "blocks/tables/natural_spline.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Lookup2D::declare_params(ParamSchema& s) {
  s.vector("breakpoints1", "-", "0, 1", "values of u1 (the table's rows), strictly increasing")
      .vector("breakpoints2", "-", "0, 1", "values of u2 (the table's columns), strictly increasing")
      .vector("table", "-", "0, 1, 1, 2", "values, row-major: n1 rows of n2 (ignored with file)")
      .text("file", "", "CSV matrix (header: label, breakpoints2; rows: breakpoint1, values); empty: the vectors")
      .file_path();
  LookupAxis::declare_method_params(s);
}

namespace {

struct Table2D {
  std::vector<double> x1, x2, z;
};

Table2D table_from(const Params& p) {
  if (p.text("file").empty()) return {p.vector("breakpoints1"), p.vector("breakpoints2"), p.vector("table")};
  const CsvFile f = read_csv_file(p.text("file"), "file", 2);
  Table2D t;
  for (size_t c = 1; c < f.names.size(); ++c) {
    char* end = nullptr;
    errno = 0;
    t.x2.push_back(std::strtod(f.names[c].c_str(), &end));
    if (f.names[c].empty() || *end != '\0')
      throw ParamError("file", "parameter 'file': '" + f.path + "': header cell '" + f.names[c] +
                                   "' is not a breakpoint of u2 (the header is a label, then the u2 breakpoints)");
  }
  t.x1 = f.columns[0];
  for (size_t r = 0; r < f.rows(); ++r)
    for (size_t c = 1; c < f.names.size(); ++c) t.z.push_back(f.columns[c][r]);
  return t;
}

}  // namespace

Lookup2D::Lookup2D(const Params& p) {
  Table2D t = table_from(p);
  axis1_ = std::make_unique<LookupAxis>(std::move(t.x1), p, "breakpoints1");
  axis2_ = std::make_unique<LookupAxis>(std::move(t.x2), p, "breakpoints2");
  const size_t n1 = axis1_->size(), n2 = axis2_->size();
  if (t.z.size() != n1 * n2)
    throw ParamError("table", "parameter 'table' has " + std::to_string(t.z.size()) + " values; " +
                                  std::to_string(n1) + " x " + std::to_string(n2) + " breakpoints need " +
                                  std::to_string(n1 * n2) + " (row-major)");
  z_ = std::move(t.z);
  if (axis1_->method() == LookupMethod::Spline)
    for (size_t i = 0; i < n1; ++i)
      row_moments_.push_back(natural_spline_moments(axis2_->breakpoints(), {z_.data() + i * n2, n2}));
  u1_ = declare_input("u1", 1);
  u2_ = declare_input("u2", 1);
  y_ = declare_output("y", 1, Depends::on({u1_, u2_}));
  if (!axis1_->kinks().empty()) {
    kink1_ = declare_zero_crossing("kink1", static_cast<int>(axis1_->kinks().size()));
    region1_ = declare_mode("region1", 0);
  }
  if (!axis2_->kinks().empty()) {
    kink2_ = declare_zero_crossing("kink2", static_cast<int>(axis2_->kinks().size()));
    region2_ = declare_mode("region2", 0);
  }
  declare_partials();
}

Lookup2D::Value Lookup2D::bilinear(const Bracket& b1, const Bracket& b2) const {
  const size_t i = static_cast<size_t>(b1.segment), j = static_cast<size_t>(b2.segment);
  const double z00 = z(i, j), z10 = z(i + 1, j), z01 = z(i, j + 1), z11 = z(i + 1, j + 1);
  const double s = b1.t, r = b2.t;
  Value v;
  v.y = (1 - s) * (1 - r) * z00 + s * (1 - r) * z10 + (1 - s) * r * z01 + s * r * z11;
  v.dy_du1 = ((1 - r) * (z10 - z00) + r * (z11 - z01)) * b1.dt_du;
  v.dy_du2 = ((1 - s) * (z01 - z00) + s * (z11 - z10)) * b2.dt_du;
  return v;
}

Lookup2D::Value Lookup2D::spline(const Bracket& b1, const Bracket& b2) const {
  const size_t n1 = axis1_->size(), n2 = axis2_->size();
  std::vector<double> rows(n1), row_slopes(n1);
  for (size_t i = 0; i < n1; ++i) {
    const ValueSlope g = natural_spline_at(axis2_->breakpoints(), {z_.data() + i * n2, n2}, row_moments_[i],
                                           b2.segment, b2.t);
    rows[i] = g.value;
    row_slopes[i] = g.slope * b2.dt_du;
  }
  const std::vector<double>& x1 = axis1_->breakpoints();
  const ValueSlope across = natural_spline_at(x1, rows, natural_spline_moments(x1, rows), b1.segment, b1.t);
  const ValueSlope along = natural_spline_at(x1, row_slopes, natural_spline_moments(x1, row_slopes), b1.segment, b1.t);
  return {across.value, across.slope * b1.dt_du, along.value};
}

Lookup2D::Value Lookup2D::evaluate(int region1, int region2, double u1, double u2) const {
  const Bracket b1 = axis1_->bracket(region1, u1), b2 = axis2_->bracket(region2, u2);
  return axis1_->method() == LookupMethod::Spline ? spline(b1, b2) : bilinear(b1, b2);
}

void Lookup2D::outputs(const Context& c) const {
  c.out(y_) = evaluate(region(c, *axis1_, region1_), region(c, *axis2_, region2_), c.in(u1_), c.in(u2_)).y;
}

void Lookup2D::partials(const Context& c, const Partials& p) const {
  const Value v = evaluate(region(c, *axis1_, region1_), region(c, *axis2_, region2_), c.in(u1_), c.in(u2_));
  p.dy_du(y_, u1_) = v.dy_du1;
  p.dy_du(y_, u2_) = v.dy_du2;
}

void Lookup2D::zero_crossings(const Context& c) const {
  for (size_t k = 0; k < axis1_->kinks().size(); ++k)
    c.zc(kink1_, static_cast<int>(k)) = c.in(u1_) - axis1_->kinks()[k];
  for (size_t k = 0; k < axis2_->kinks().size(); ++k)
    c.zc(kink2_, static_cast<int>(k)) = c.in(u2_) - axis2_->kinks()[k];
}

void Lookup2D::update_modes(const Context& c) const {
  auto update = [&c](const LookupAxis& a, ZeroCrossing zc, Mode m, double u) {
    if (a.kinks().empty()) return;
    std::vector<int> crossed(a.kinks().size());
    for (size_t k = 0; k < crossed.size(); ++k) crossed[k] = c.crossed(zc, static_cast<int>(k));
    c.set_mode(m, a.region_of(u, crossed, c.mode(m)));
  };
  update(*axis1_, kink1_, region1_, c.in(u1_));
  update(*axis2_, kink2_, region2_, c.in(u2_));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Lookup2D, "Lookup2D", "tables",
                        "y = f(u1, u2) from a 2-D table: bilinear, nearest or tensor natural spline")
