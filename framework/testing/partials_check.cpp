#include "framework/testing/partials_check.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace blocksim::testing {
namespace {

// "y[0]" or "dx/dt of x[1]" for a row; "u[0]" or "x[1]" for a column.
std::string row_name(const Block& b, const BlockHarness::LocalPartials& lp, int row, const std::vector<int>& out_w) {
  if (row >= lp.ny) return "d" + std::to_string(row - lp.ny) + "-th state/dt";
  int o = 0;
  while (row >= out_w[static_cast<size_t>(o)]) row -= out_w[static_cast<size_t>(o++)];
  return b.outputs_decl()[static_cast<size_t>(o)].name + "[" + std::to_string(row) + "]";
}

}  // namespace

std::vector<std::string> partials_mismatches(BlockHarness& h, double t, double rtol, double step) {
  const Block& block = h.block();
  if (!block.provides_partials()) throw std::logic_error("block provides no partials");
  const BlockHarness::LocalPartials lp = h.partials(t);
  const std::vector<double> f0 = h.evaluate_flat(t);
  std::vector<int> out_w;
  {
    // Output widths from the base evaluation: rows before the states, per port.
    int remaining = lp.ny;
    for (size_t o = 0; o < block.outputs_decl().size(); ++o) {
      out_w.push_back(static_cast<int>(h.output_vec(block.outputs_decl()[o].name).size()));
      remaining -= out_w.back();
    }
    if (remaining != 0) throw std::logic_error("output widths do not add up");
  }
  // Central differences with the modes the block chose at the point.
  const bool followed = h.follow_modes();
  h.set_follow_modes(false);
  std::vector<std::string> out;
  const int rows = lp.ny + lp.nx;
  auto column = [&](int col, double& v, const std::string& name) {
    const double saved = v;
    const double inc = v != 0 ? step * std::abs(v) : step;
    v = saved + inc;
    const std::vector<double> fp = h.evaluate_flat(t);
    v = saved - inc;
    const std::vector<double> fm = h.evaluate_flat(t);
    v = saved;
    for (int r = 0; r < rows; ++r) {
      const double fd = (fp[r] - fm[r]) / (2 * inc);
      const double a = lp.at(r, col);
      const double f_scale = std::max({std::abs(f0[r]), std::abs(fp[r]), std::abs(fm[r])});
      const double tol = rtol * std::max(std::abs(a), std::abs(fd)) + 1e3 * DBL_EPSILON * f_scale / inc;
      if (!(std::abs(a - fd) <= tol)) {
        std::ostringstream m;
        m << "d " << row_name(block, lp, r, out_w) << " / d " << name << ": analytic " << a
          << ", central difference " << fd;
        out.push_back(m.str());
      }
    }
  };
  int col = 0;
  for (size_t p = 0; p < block.inputs().size(); ++p) {
    std::vector<double>& u = h.input(static_cast<int>(p));
    for (size_t j = 0; j < u.size(); ++j)
      column(col++, u[j], block.inputs()[p].name + "[" + std::to_string(j) + "]");
  }
  std::vector<double>& x = h.states();
  for (int k = 0; k < lp.nx; ++k) column(col++, x[static_cast<size_t>(k)], "state " + std::to_string(k));
  h.set_follow_modes(followed);
  return out;
}

}  // namespace blocksim::testing
