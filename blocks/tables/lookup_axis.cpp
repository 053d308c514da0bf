#include "blocks/tables/lookup_axis.h"

#include <algorithm>
#include <sstream>

#include "framework/error.h"

namespace blocksim::blocks {

void LookupAxis::declare_method_params(ParamSchema& s) {
  s.text("method", "linear", "linear, nearest or spline (natural cubic spline)",
         checks::one_of({"linear", "nearest", "spline"}))
      .text("extrapolation", "clip",
            "beyond the breakpoints: clip (hold the end value) or extrapolate (continue the end "
            "segment; a spline continues along its end tangent)",
            checks::one_of({"clip", "extrapolate"}));
}

LookupAxis::LookupAxis(std::vector<double> breakpoints, const Params& p, const std::string& param)
    : x_(std::move(breakpoints)), clip_(p.text("extrapolation") == "clip") {
  const std::string& m = p.text("method");
  method_ = m == "nearest" ? LookupMethod::Nearest : m == "spline" ? LookupMethod::Spline : LookupMethod::Linear;
  if (x_.size() < 2)
    throw ParamError(param, "parameter '" + param + "' needs at least 2 breakpoints, got " + std::to_string(x_.size()));
  for (size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) {
      std::ostringstream why;
      why << "parameter '" << param << "' must be strictly increasing: element " << i + 1 << " (" << x_[i]
          << ") is not above element " << i << " (" << x_[i - 1] << ")";
      throw ParamError(param, why.str());
    }
  switch (method_) {
    case LookupMethod::Linear:
      for (size_t i = clip_ ? 0 : 1; i < (clip_ ? x_.size() : x_.size() - 1); ++i) kinks_.push_back(x_[i]);
      break;
    case LookupMethod::Nearest:
      for (size_t i = 0; i + 1 < x_.size(); ++i) kinks_.push_back(0.5 * (x_[i] + x_[i + 1]));
      break;
    case LookupMethod::Spline:
      if (clip_) kinks_ = {x_.front(), x_.back()};
      break;
  }
}

int LookupAxis::region_of(double u, std::span<const int> crossed, int current) const {
  const int n = static_cast<int>(kinks_.size());
  for (int k = 0; k < n; ++k) {
    const bool on_kink = u == kinks_[static_cast<size_t>(k)] || crossed[static_cast<size_t>(k)] != 0;
    if (!on_kink) continue;
    // A located crossing sits on the kink up to rounding: its direction decides.
    if (crossed[static_cast<size_t>(k)] > 0) return k + 1;
    if (crossed[static_cast<size_t>(k)] < 0) return k;
    return current == k + 1 ? k + 1 : k;
  }
  return static_cast<int>(std::upper_bound(kinks_.begin(), kinks_.end(), u) - kinks_.begin());
}

int LookupAxis::segment_of(double u) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), u);
  const int i = static_cast<int>(it - x_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(x_.size()) - 2);
}

Bracket LookupAxis::in_segment(int segment, double u) const {
  const size_t i = static_cast<size_t>(segment);
  const double h = x_[i + 1] - x_[i];
  return {segment, (u - x_[i]) / h, 1.0 / h};
}

Bracket LookupAxis::bracket(int region, double u) const {
  const int last = static_cast<int>(x_.size()) - 2;
  const int top = regions() - 1;
  switch (method_) {
    case LookupMethod::Nearest:  // region r holds breakpoint r's value
      return region <= last ? Bracket{region, 0.0, 0.0} : Bracket{last, 1.0, 0.0};
    case LookupMethod::Linear:
      if (!clip_) return in_segment(region, u);
      if (region == 0) return {0, 0.0, 0.0};
      if (region == top) return {last, 1.0, 0.0};
      return in_segment(region - 1, u);
    case LookupMethod::Spline:
      if (clip_ && region == 0) return {0, 0.0, 0.0};
      if (clip_ && region == top) return {last, 1.0, 0.0};
      return in_segment(segment_of(u), u);
  }
  return {};
}

}  // namespace blocksim::blocks
