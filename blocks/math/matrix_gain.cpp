#include "blocks/math/matrix_gain.h"

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void MatrixGain::declare_params(ParamSchema& s) {
  s.vector("K", "-", "1", "the matrix, row-major", checks::not_empty())
      .integer("rows", "1", "number of rows of K (outputs)", checks::positive());
}

MatrixGain::MatrixGain(const Params& p) : k_(p.vector("K")), rows_(p.integer("rows")) {
  if (k_.size() % static_cast<size_t>(rows_) != 0)
    throw ParamError("K", "parameter 'K' has " + std::to_string(k_.size()) + " values, not a multiple of rows = " +
                              std::to_string(rows_));
  cols_ = static_cast<int>(k_.size()) / rows_;
  u_ = declare_input("u", cols_);
  y_ = declare_output("y", rows_, Depends::on({u_}));
  declare_partials();
}

void MatrixGain::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (int i = 0; i < rows_; ++i) {
    double s = 0;
    for (int j = 0; j < cols_; ++j) s += k_[static_cast<size_t>(i * cols_ + j)] * u[static_cast<size_t>(j)];
    y[static_cast<size_t>(i)] = s;
  }
}

void MatrixGain::partials(const Context&, const Partials& p) const {
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j)
      if (double k = k_[static_cast<size_t>(i * cols_ + j)]; k != 0) p.dy_du(y_, u_, i, j) = k;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::MatrixGain, "MatrixGain", "math", "y = K u, K a matrix (row-major)")
