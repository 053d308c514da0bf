#include "framework/analysis/analysis_blocks.h"

namespace blocksim::analysis {

AnalysisInput::AnalysisInput(bool opens, double initial) : opens_(opens) {
  u_ = declare_input("u");
  y_ = declare_output("y", 1, opens ? Depends::none() : Depends::on({u_}));
  d_ = declare_state("d", initial, 1.0);
  declare_partials();
}

void AnalysisInput::outputs(const Context& c) const { c.out(y_) = (opens_ ? 0.0 : c.in(u_)) + c.x(d_); }

void AnalysisInput::derivatives(const Context& c) const { c.dx(d_) = 0; }

void AnalysisInput::partials(const Context&, const Partials& p) const {
  if (!opens_) p.dy_du(y_, u_) = 1;
  p.dy_dx(y_, d_) = 1;
}

AnalysisOutput::AnalysisOutput(double nominal) {
  u_ = declare_input("u");
  w_ = declare_state("w", 0.0, nominal);
  declare_partials();
}

void AnalysisOutput::outputs(const Context&) const {}

void AnalysisOutput::derivatives(const Context& c) const { c.dx(w_) = c.in(u_); }

void AnalysisOutput::partials(const Context&, const Partials& p) const { p.df_du(w_, u_) = 1; }

}  // namespace blocksim::analysis
