#include "framework/block.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include "framework/error.h"

namespace blocksim {

void Context::set_x(State s, double value, int i) const {
  if (x_mut_ == nullptr)
    throw std::logic_error("Context::set_x is allowed only in Block::initialize");
  x_mut_[s.offset + i] = value;
}

void Block::derivatives(const Context&) const {}
void Block::initialize(const Context&) const {}
void Block::discontinuities(double, double, std::vector<double>&) const {}
std::string Block::check_widths(std::span<const int>) const { return ""; }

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

}  // namespace blocksim
