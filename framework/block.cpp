#include "framework/block.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "framework/error.h"

namespace blocksim {

void Context::set_x(State s, double value, int i) const {
  if (x_mut_ == nullptr)
    throw std::logic_error("Context::set_x is allowed only in Block::initialize and Block::on_crossing");
  x_mut_[s.offset + i] = value;
}

void Context::set_mode(Mode m, int value, int i) const {
  if (access_ != Access::Initialize && access_ != Access::Modes && access_ != Access::Crossing)
    throw std::logic_error("Context::set_mode is allowed only in initialize, update_modes and on_crossing");
  h_->modes[h_->mode_at[m.index] + i] = value;
}

std::span<double> Context::zc_vec(ZeroCrossing z) const {
  if (access_ != Access::ZeroCrossings)
    throw std::logic_error("Context::zc is allowed only in Block::zero_crossings");
  return {h_->zc + h_->zc_at[z.index], static_cast<size_t>(h_->zc_width[z.index])};
}

std::span<double> Context::xd_next(DiscreteState s) const {
  if (access_ != Access::Update) throw std::logic_error("Context::xd_next is allowed only in Block::update");
  return {h_->xd_next + h_->xd_at[s.index], static_cast<size_t>(h_->xd_width[s.index])};
}

void Context::set_xd(DiscreteState s, double value, int i) const {
  if (access_ != Access::Initialize) throw std::logic_error("Context::set_xd is allowed only in Block::initialize");
  h_->xd[h_->xd_at[s.index] + i] = value;
}

void Block::derivatives(const Context&) const {}
void Block::initialize(const Context&) const {}
void Block::discontinuities(double, double, std::vector<double>&) const {}
std::string Block::check_widths(std::span<const int>) const { return ""; }
void Block::zero_crossings(const Context&) const {}
void Block::update_modes(const Context&) const {}
void Block::on_crossing(const Context&) const {}
void Block::update(const Context&) const {}
void Block::partials(const Context&, const Partials&) const {}

SampleTime Block::sample_time() const {
  if (sample_time_declared_) return sample_time_;
  return num_states_ > 0 || inputs_.empty() ? SampleTime::continuous() : SampleTime::inherited();
}

int Block::find_input(const std::string& name) const {
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Block::find_output(const std::string& name) const {
  for (size_t i = 0; i < outputs_.size(); ++i)
    if (outputs_[i].name == name) return static_cast<int>(i);
  return -1;
}

bool Block::feeds_through(int out, int in) const {
  const Depends& d = outputs_.at(out).depends;
  if (d.all) return true;
  return std::find(d.inputs.begin(), d.inputs.end(), in) != d.inputs.end();
}

InputPort Block::declare_input(std::string name, Width width, std::string unit) {
  if (find_input(name) >= 0) throw std::logic_error("duplicate input port '" + name + "'");
  if (width.same_as_input >= 0) throw std::logic_error("an input cannot take Width::of");
  inputs_.push_back({std::move(name), width, std::move(unit)});
  return InputPort{static_cast<int>(inputs_.size()) - 1};
}

OutputPort Block::declare_output(std::string name, Width width, Depends depends,
                                 std::string unit) {
  if (find_output(name) >= 0) throw std::logic_error("duplicate output port '" + name + "'");
  if (width.inherit) throw std::logic_error("an output's width is fixed or Width::of(input)");
  assert(width.same_as_input < static_cast<int>(inputs_.size()));
  for (int in : depends.inputs) assert(in >= 0 && in < static_cast<int>(inputs_.size()));
  outputs_.push_back({std::move(name), width, std::move(depends), std::move(unit)});
  return OutputPort{static_cast<int>(outputs_.size()) - 1};
}

State Block::declare_state(std::string name, double initial, double nominal, std::string unit,
                           int width) {
  if (width < 1) throw std::logic_error("state '" + name + "' needs width >= 1");
  if (!(nominal > 0)) throw std::logic_error("state '" + name + "' needs a nominal magnitude > 0");
  State s{num_states_, width};
  states_.push_back({std::move(name), num_states_, width, initial, nominal, std::move(unit)});
  num_states_ += width;
  return s;
}

namespace {
void check_hybrid_width(const Width& width, size_t num_inputs, const std::string& what) {
  if (width.inherit || width.sum_of_inputs)
    throw std::logic_error(what + ": a width is fixed or Width::of(input)");
  if (width.same_as_input < 0 && width.fixed < 1) throw std::logic_error(what + " needs width >= 1");
  if (width.same_as_input >= static_cast<int>(num_inputs))
    throw std::logic_error(what + ": Width::of an undeclared input");
}
}  // namespace

ZeroCrossing Block::declare_zero_crossing(std::string name, Width width, Crossing direction) {
  check_hybrid_width(width, inputs_.size(), "zero crossing '" + name + "'");
  zero_crossings_.push_back({std::move(name), width, direction});
  return ZeroCrossing{static_cast<int>(zero_crossings_.size()) - 1};
}

Mode Block::declare_mode(std::string name, int initial, Width width) {
  check_hybrid_width(width, inputs_.size(), "mode '" + name + "'");
  modes_.push_back({std::move(name), width, initial});
  return Mode{static_cast<int>(modes_.size()) - 1};
}

DiscreteState Block::declare_discrete_state(std::string name, double initial, Width width) {
  check_hybrid_width(width, inputs_.size(), "discrete state '" + name + "'");
  discrete_states_.push_back({std::move(name), width, initial});
  return DiscreteState{static_cast<int>(discrete_states_.size()) - 1};
}

void Block::declare_sample_time(SampleTime st, InputRates inputs) {
  if (!(st.is_inherited() || st.is_continuous() || st.is_constant() ||
        (st.is_discrete() && std::isfinite(st.offset) && st.offset >= 0 && st.offset < st.period)))
    throw std::logic_error("a discrete sample time needs a period > 0 and an offset in [0, period)");
  sample_time_declared_ = true;
  sample_time_ = st;
  input_rates_ = inputs;
}

}  // namespace blocksim
