// One axis of a lookup table: its breakpoints, how a value between them is found
// (linear, nearest, natural cubic spline) and what happens beyond them (clip: hold
// the end value; extrapolate: continue the end segment). Lookup1D and Lookup2D share it.
//
// Where the table's slope jumps (a kink) the axis declares a zero-crossing surface
// u - kink, and the block's mode on this axis is the region between two kinks; the
// outputs use the region's formula while the solver integrates, so every step sees
// a smooth function (Simulink's Lookup Table blocks do the same). The kinks are:
//   linear:  every interior breakpoint, and both ends when clipping;
//   nearest: the midpoints between breakpoints (the output jumps there);
//   spline:  both ends when clipping only (a natural spline is C2 inside, and so is
//            its tangent extension outside), so the interior needs no surface.
// Region r lies between kinks r-1 and r (region 0 below the first kink).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "framework/param.h"

namespace blocksim::blocks {

enum class LookupMethod { Linear, Nearest, Spline };

// Segment i (breakpoints i, i+1) and the local coordinate t = (u - x_i)/h_i there,
// with dt/du (0 where the output is held: a clipped end, nearest).
struct Bracket {
  int segment = 0;
  double t = 0;
  double dt_du = 0;
};

class LookupAxis {
 public:
  // Parameters "method" and "extrapolation" (shared by both lookup blocks).
  static void declare_method_params(ParamSchema& s);
  // breakpoints: at least 2, strictly increasing (ParamError naming `param` if not).
  LookupAxis(std::vector<double> breakpoints, const Params& p, const std::string& param);

  LookupMethod method() const { return method_; }
  const std::vector<double>& breakpoints() const { return x_; }
  size_t size() const { return x_.size(); }
  const std::vector<double>& kinks() const { return kinks_; }
  int regions() const { return static_cast<int>(kinks_.size()) + 1; }

  // The region u lies in; on a kink (u == kink) the side a located crossing goes to
  // (crossed[k] = +1 rising, -1 falling, 0 none), else the current region's side.
  int region_of(double u, std::span<const int> crossed, int current) const;
  // Segment and local coordinate of u evaluated with region r's formula.
  Bracket bracket(int region, double u) const;

 private:
  int segment_of(double u) const;  // the segment containing u, clamped to the ends
  Bracket in_segment(int segment, double u) const;

  std::vector<double> x_;
  LookupMethod method_;
  bool clip_;
  std::vector<double> kinks_;
};

}  // namespace blocksim::blocks
