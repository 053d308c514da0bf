// Switch: passes its first or third input depending on the second.
//   y = in1 if criterion(in2) holds, else in3
//   criterion: "u2>=threshold", "u2>threshold" or "u2~=0"
// Ports: in in1 (any width), in in2 (scalar control), in in3 (width of in1),
// out y (width of in1). Parameters: threshold [-], criterion [-] (text).
// Its switching depends on a signal, so it reports no discontinuity times; for the
// threshold criteria it declares the surface "threshold" = in2 - threshold and a mode
// (1: in1 passes, 0: in3 passes) that switches where in2 crosses the threshold. The
// criterion u2~=0 has no surface: it changes only at the instant in2 is exactly 0.
// Partials: dy[i]/din1[i] = 1 while in1 passes, dy[i]/din3[i] = 1 while in3 does;
// none on in2, which only selects.
#pragma once

#include <span>
#include <string>

#include "framework/block.h"

namespace blocksim::blocks {

class Switch : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Switch(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> widths) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  enum class Criterion { AtLeast, Above, NonZero };
  bool passes_first(double u2) const;

  double threshold_;
  Criterion criterion_;
  InputPort in1_;
  InputPort in2_;
  InputPort in3_;
  OutputPort y_;
  ZeroCrossing threshold_zc_;
  Mode first_;
};

}  // namespace blocksim::blocks
