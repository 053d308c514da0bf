// Runs one block alone with fixed inputs and states, for unit tests (the Drake way:
// blocks tested without a diagram). Widths come from the inputs you set.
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

 private:
  const StateDecl& find_state(const std::string& name) const;
  void layout();
  Context context(double t, bool for_init);

  std::unique_ptr<Block> block_;
  std::vector<std::vector<double>> in_values_;
  std::vector<std::vector<double>> out_values_;
  std::vector<const double*> in_ptr_;
  std::vector<int> in_width_;
  std::vector<double*> out_ptr_;
  std::vector<int> out_width_;
  std::vector<double> x_, dx_;
};

}  // namespace blocksim::testing
