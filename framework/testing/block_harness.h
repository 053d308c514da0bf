// Runs one block alone with fixed inputs and states, for unit tests (the Drake way:
// blocks tested without a diagram). Widths come from the inputs you set.
// Modes follow the inputs by default (update_modes runs before every evaluation, as
// with zero-crossing detection off); set_follow_modes(false) holds them, as the
// engine does between events, so a test can drive them with update_modes,
// set_crossing and on_crossing. Discrete blocks: outputs at a hit, then update().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim::testing {

class BlockHarness {
 public:
  // Creates the block through the registry; numeric texts are plain expressions.
  explicit BlockHarness(const std::string& type,
                        const std::map<std::string, std::string>& params = {});
  explicit BlockHarness(std::unique_ptr<Block> block);

  const Block& block() const { return *block_; }

  void set_input(const std::string& port, double value) { set_input(port, std::vector{value}); }
  void set_input(const std::string& port, std::vector<double> values);

  // States, block-local, initialised from the declared initial values.
  std::vector<double>& states() { return x_; }
  double state(const std::string& name, int i = 0) const;
  void set_state(const std::string& name, double value, int i = 0);

  // Runs the block's `initialize` at t (inputs must be set), as the engine does at start.
  void initialize(double t);
  void compute_outputs(double t);
  double output(const std::string& port, int i = 0) const;
  std::vector<double> output_vec(const std::string& port) const;
  // Outputs then derivatives at t; returns dx/dt of every state.
  std::vector<double> derivatives(double t);
  double derivative(const std::string& state, int i = 0);  // from the last derivatives() call
  std::vector<double> discontinuities(double t0, double t_end) const;

  // --- Analytic partials (framework/testing/partials_check.h compares them with FD) ---
  // Rows: every output element, then every state derivative; columns: every input
  // element, then every state (Partials' layout), row-major.
  struct LocalPartials {
    int ny = 0, nu = 0, nx = 0;
    std::vector<double> values;
    double at(int row, int col) const { return values[static_cast<size_t>(row) * (nu + nx) + col]; }
  };
  // Outputs at t (modes following as for compute_outputs), then the block's partials.
  LocalPartials partials(double t);
  // Outputs then derivatives at t, flattened in the rows' order above.
  std::vector<double> evaluate_flat(double t);
  // Input port values by index, for perturbing them element by element.
  std::vector<double>& input(int port) { return in_values_.at(static_cast<size_t>(port)); }

  // --- Modes, zero crossings, discrete states ---
  void set_follow_modes(bool follow) { follow_modes_ = follow; }
  bool follow_modes() const { return follow_modes_; }
  int mode(const std::string& name, int i = 0);
  void set_mode(const std::string& name, int value, int i = 0);
  void update_modes(double t);  // after computing the outputs at t
  // Outputs at t, then every surface, flattened in declaration order.
  std::vector<double> zero_crossings(double t);
  double zero_crossing(const std::string& surface, int i = 0);  // from the last zero_crossings()
  // What the engine tells the block at an event instant (c.crossed()).
  void set_crossing(const std::string& surface, int direction, int i = 0);
  void clear_crossings();
  void on_crossing(double t);  // may reset states()
  double discrete_state(const std::string& name, int i = 0);
  void set_discrete_state(const std::string& name, double value, int i = 0);
  // One sample hit: outputs from the current discrete states, then update(); the next
  // states become current.
  void sample_hit(double t);

 private:
  const StateDecl& find_state(const std::string& name) const;
  void layout();
  Context context(double t, bool for_init, Access access = Access::None);
  void layout_hybrid();  // (re)sizes the hybrid buffers for the current input widths
  void follow(double t);
  int find_decl(const std::string& name, const char* what) const;

  std::unique_ptr<Block> block_;
  std::vector<std::vector<double>> in_values_;
  std::vector<std::vector<double>> out_values_;
  std::vector<const double*> in_ptr_;
  std::vector<int> in_width_;
  std::vector<double*> out_ptr_;
  std::vector<int> out_width_;
  std::vector<double> x_, dx_;
  bool follow_modes_ = true;
  std::vector<int> mode_at_, mode_width_, zc_at_, zc_width_, xd_at_, xd_width_;
  std::vector<int> modes_;
  std::vector<double> zc_, xd_, xd_next_;
  std::vector<signed char> crossed_;
  HybridView view_;
};

}  // namespace blocksim::testing
