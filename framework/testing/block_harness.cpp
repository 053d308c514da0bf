#include "framework/testing/block_harness.h"

#include <stdexcept>

#include "framework/param_binding.h"
#include "framework/registry.h"

namespace blocksim::testing {

BlockHarness::BlockHarness(const std::string& type,
                           const std::map<std::string, std::string>& params) {
  const BlockType& t = Registry::instance().get(type);
  block_ = t.create(bind_params(t.schema, params, NameLookup{}));
  layout();
}

BlockHarness::BlockHarness(std::unique_ptr<Block> block) : block_(std::move(block)) { layout(); }

void BlockHarness::layout() {
  const auto& ins = block_->inputs();
  in_values_.assign(ins.size(), {});
  for (size_t i = 0; i < ins.size(); ++i)
    in_values_[i].assign(ins[i].width.inherit ? 1 : ins[i].width.fixed, 0.0);
  x_.assign(block_->num_states(), 0.0);
  dx_.assign(block_->num_states(), 0.0);
  for (const auto& s : block_->states())
    for (int i = 0; i < s.width; ++i) x_[s.offset + i] = s.initial;
}

void BlockHarness::set_input(const std::string& port, std::vector<double> values) {
  int i = block_->find_input(port);
  if (i < 0) throw std::invalid_argument("no input port '" + port + "'");
  const Width& w = block_->inputs()[i].width;
  if (!w.inherit && static_cast<int>(values.size()) != w.fixed)
    throw std::invalid_argument("input '" + port + "' has width " + std::to_string(w.fixed));
  in_values_[i] = std::move(values);
}

const StateDecl& BlockHarness::find_state(const std::string& name) const {
  for (const auto& s : block_->states())
    if (s.name == name) return s;
  throw std::invalid_argument("no state '" + name + "'");
}

double BlockHarness::state(const std::string& name, int i) const {
  return x_[find_state(name).offset + i];
}

void BlockHarness::set_state(const std::string& name, double value, int i) {
  x_[find_state(name).offset + i] = value;
}

Context BlockHarness::context(double t, bool for_init) {
  const auto& ins = block_->inputs();
  const auto& outs = block_->outputs_decl();
  in_ptr_.resize(ins.size());
  in_width_.resize(ins.size());
  for (size_t i = 0; i < ins.size(); ++i) {
    in_ptr_[i] = in_values_[i].data();
    in_width_[i] = static_cast<int>(in_values_[i].size());
  }
  out_values_.resize(outs.size());
  out_ptr_.resize(outs.size());
  out_width_.resize(outs.size());
  for (size_t o = 0; o < outs.size(); ++o) {
    const Width& w = outs[o].width;
    int n = w.fixed;
    if (w.same_as_input >= 0) n = in_width_[w.same_as_input];
    if (w.sum_of_inputs) {
      n = 0;
      for (int wi : in_width_) n += wi;
    }
    out_values_[o].resize(n, 0.0);
    out_ptr_[o] = out_values_[o].data();
    out_width_[o] = n;
  }
  return Context(t, in_ptr_.data(), in_width_.data(), out_ptr_.data(), out_width_.data(),
                 x_.data(), dx_.data(), for_init ? x_.data() : nullptr);
}

void BlockHarness::initialize(double t) { block_->initialize(context(t, true)); }

void BlockHarness::compute_outputs(double t) { block_->outputs(context(t, false)); }

double BlockHarness::output(const std::string& port, int i) const {
  return output_vec(port).at(i);
}

std::vector<double> BlockHarness::output_vec(const std::string& port) const {
  int o = block_->find_output(port);
  if (o < 0) throw std::invalid_argument("no output port '" + port + "'");
  if (o >= static_cast<int>(out_values_.size()))
    throw std::logic_error("call compute_outputs first");
  return out_values_[o];
}

std::vector<double> BlockHarness::derivatives(double t) {
  Context c = context(t, false);
  block_->outputs(c);
  std::fill(dx_.begin(), dx_.end(), 0.0);
  block_->derivatives(c);
  return dx_;
}

double BlockHarness::derivative(const std::string& state, int i) {
  return dx_[find_state(state).offset + i];
}

std::vector<double> BlockHarness::discontinuities(double t0, double t_end) const {
  std::vector<double> times;
  block_->discontinuities(t0, t_end, times);
  return times;
}

}  // namespace blocksim::testing
