// Lookup2D: y = f(u1, u2), a two-dimensional table (Simulink's 2-D Lookup Table).
// table[i][j] is the value at (breakpoints1[i], breakpoints2[j]).
//   linear:  bilinear in the cell, with t1, t2 the local coordinates (lookup_axis.h):
//            y = (1-t1)(1-t2) z_ij + t1 (1-t2) z_i+1,j + (1-t1) t2 z_i,j+1 + t1 t2 z_i+1,j+1
//   nearest: z at the nearest breakpoints
//   spline:  tensor-product natural cubic spline: a spline along u2 through each row,
//            then a spline along u1 through those rows' values (de Boor, A Practical
//            Guide to Splines, ch. XVII). Since a spline is linear in its data,
//            dy/du2 is the u1-spline of the rows' slopes.
//   extrapolation per axis as in Lookup1D (clip or extrapolate).
// Zero-crossing surfaces "kink1" (u1 - kink) and "kink2" (u2 - kink) where the slope
// jumps along that axis; modes "region1", "region2".
// Ports: in u1, u2 (scalars), out y (scalar).
// Parameters: breakpoints1 [units of u1], breakpoints2 [units of u2] (>= 2 each,
// strictly increasing), table [units of y] (row-major, n1*n2 values), or file: a CSV
// matrix whose header row is a label then breakpoints2, and whose rows are a
// breakpoint1 then that row of the table; method, extrapolation.
// Partials: dy/du1, dy/du2 of the current regions' formula.
#pragma once

#include <memory>
#include <vector>

#include "blocks/tables/lookup_axis.h"
#include "framework/block.h"

namespace blocksim::blocks {

class Lookup2D : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Lookup2D(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

  struct Value {
    double y = 0, dy_du1 = 0, dy_du2 = 0;
  };
  Value evaluate(int region1, int region2, double u1, double u2) const;

 private:
  Value spline(const Bracket& b1, const Bracket& b2) const;
  Value bilinear(const Bracket& b1, const Bracket& b2) const;
  double z(size_t i, size_t j) const { return z_[i * axis2_->size() + j]; }
  int region(const Context& c, const LookupAxis& a, Mode m) const {
    return a.kinks().empty() ? 0 : c.mode(m);
  }

  std::unique_ptr<LookupAxis> axis1_, axis2_;
  std::vector<double> z_;                     // row-major n1 x n2
  std::vector<std::vector<double>> row_moments_;  // spline: per row, along u2
  InputPort u1_, u2_;
  OutputPort y_;
  ZeroCrossing kink1_, kink2_;
  Mode region1_, region2_;
};

}  // namespace blocksim::blocks
