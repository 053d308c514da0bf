#include "blocks/continuous/state_space.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void StateSpace::declare_params(ParamSchema& s) {
  s.vector("A", "-", "-1", "state matrix, n x n, row-major", checks::not_empty())
      .vector("B", "-", "1", "input matrix, n x m, row-major", checks::not_empty())
      .vector("C", "-", "1", "output matrix, p x n, row-major", checks::not_empty())
      .vector("D", "-", "0", "feedthrough matrix, p x m, row-major (one 0: none)", checks::not_empty())
      .vector("x0", "-", "0", "initial state, n values (or one for all)", checks::not_empty());
}

namespace {

std::string count(size_t n) { return std::to_string(n); }

int columns_of(const std::vector<double>& m, int rows, const char* name, const char* shape) {
  if (m.size() % static_cast<size_t>(rows) != 0)
    throw ParamError(name, std::string("parameter '") + name + "' has " + count(m.size()) + " values, not " +
                               shape + " with " + std::to_string(rows) + " " + (name[0] == 'B' ? "rows" : "columns"));
  return static_cast<int>(m.size()) / rows;
}

}  // namespace

std::vector<StateSpace::Entry> StateSpace::nonzeros(const std::vector<double>& m, int cols) {
  std::vector<Entry> out;
  for (size_t k = 0; k < m.size(); ++k)
    if (m[k] != 0) out.push_back({static_cast<int>(k) / cols, static_cast<int>(k) % cols, m[k]});
  return out;
}

StateSpace::StateSpace(const Params& p) {
  const std::vector<double>& a = p.vector("A");
  n_ = static_cast<int>(std::lround(std::sqrt(static_cast<double>(a.size()))));
  if (static_cast<size_t>(n_ * n_) != a.size())
    throw ParamError("A", "parameter 'A' has " + count(a.size()) + " values; it must be square (n x n)");
  m_ = columns_of(p.vector("B"), n_, "B", "n x m");
  p_ = columns_of(p.vector("C"), n_, "C", "p x n");
  const std::vector<double>& d = p.vector("D");
  const bool no_d = d.size() == 1 && d[0] == 0;
  if (!no_d && d.size() != static_cast<size_t>(p_ * m_))
    throw ParamError("D", "parameter 'D' has " + count(d.size()) + " values; C and B make it " +
                              std::to_string(p_) + " x " + std::to_string(m_) + " (or give 0 for none)");
  std::vector<double> x0 = p.vector("x0");
  if (x0.size() == 1) x0.assign(static_cast<size_t>(n_), x0[0]);
  if (x0.size() != static_cast<size_t>(n_))
    throw ParamError("x0", "parameter 'x0' has " + count(x0.size()) + " values for " + std::to_string(n_) + " states");
  a_ = nonzeros(a, n_);
  b_ = nonzeros(p.vector("B"), m_);
  c_ = nonzeros(p.vector("C"), n_);
  if (!no_d) d_ = nonzeros(d, m_);
  u_ = declare_input("u", m_);
  y_ = declare_output("y", p_, d_.empty() ? Depends::none() : Depends::on({u_}));
  x_ = declare_state("x", 0.0, 1.0, "", n_);
  // declare_state takes one initial value; x0 per element is set in initialize().
  x0_ = std::move(x0);
  declare_partials();
}

void StateSpace::initialize(const Context& c) const {
  for (int i = 0; i < n_; ++i) c.set_x(x_, x0_[static_cast<size_t>(i)], i);
}

void StateSpace::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  std::fill(y.begin(), y.end(), 0.0);
  for (const Entry& e : c_) y[static_cast<size_t>(e.row)] += e.value * c.x(x_, e.col);
  if (d_.empty()) return;  // u is not read when it does not feed through
  auto u = c.in_vec(u_);
  for (const Entry& e : d_) y[static_cast<size_t>(e.row)] += e.value * u[static_cast<size_t>(e.col)];
}

void StateSpace::derivatives(const Context& c) const {
  auto dx = c.dx_vec(x_);
  auto u = c.in_vec(u_);
  std::fill(dx.begin(), dx.end(), 0.0);
  for (const Entry& e : a_) dx[static_cast<size_t>(e.row)] += e.value * c.x(x_, e.col);
  for (const Entry& e : b_) dx[static_cast<size_t>(e.row)] += e.value * u[static_cast<size_t>(e.col)];
}

void StateSpace::partials(const Context&, const Partials& p) const {
  for (const Entry& e : a_) p.df_dx(x_, x_, e.row, e.col) = e.value;
  for (const Entry& e : b_) p.df_du(x_, u_, e.row, e.col) = e.value;
  for (const Entry& e : c_) p.dy_dx(y_, x_, e.row, e.col) = e.value;
  for (const Entry& e : d_) p.dy_du(y_, u_, e.row, e.col) = e.value;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::StateSpace, "StateSpace", "continuous",
                        "dx/dt = A x + B u, y = C x + D u (matrices row-major)")
