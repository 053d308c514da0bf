// Lookup1D: y = f(u), a one-dimensional table (Simulink's 1-D Lookup Table).
//   linear:  y = y_i + t (y_{i+1} - y_i),  t = (u - x_i)/(x_{i+1} - x_i)
//   nearest: y = y_i of the nearest breakpoint (ties go up)
//   spline:  natural cubic spline through the points (natural_spline.h)
//   extrapolation clip: y = y_0 below x_0, y_{n-1} above x_{n-1}; extrapolate: the
//   end segment continued (the spline along its end tangent).
// Zero-crossing surfaces "kink" (u - kink_k) where the slope or value jumps, and a
// mode "region" selecting the formula between them (lookup_axis.h).
// Ports: in u (scalar), out y (scalar). Modes: region.
// Parameters: breakpoints [units of u] and table [units of y] (vectors of equal
// length >= 2, breakpoints strictly increasing), or file (a CSV, relative to the
// diagram) with x_column and y_column (default: its first two columns); method,
// extrapolation.
// Partials: dy/du = the current region's slope (0 where clipped or nearest).
#pragma once

#include <memory>
#include <vector>

#include "blocks/tables/lookup_axis.h"
#include "blocks/tables/natural_spline.h"
#include "framework/block.h"

namespace blocksim::blocks {

class Lookup1D : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Lookup1D(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

  // y and dy/du at u in region r (also for tests and other blocks' tables).
  ValueSlope evaluate(int region, double u) const;

 private:
  int region(const Context& c) const { return axis_->kinks().empty() ? 0 : c.mode(region_); }

  std::unique_ptr<LookupAxis> axis_;
  std::vector<double> y_;
  std::vector<double> moments_;  // spline only
  InputPort u_;
  OutputPort y_out_;
  ZeroCrossing kink_;
  Mode region_;
};

}  // namespace blocksim::blocks
