#include "framework/testing/block_harness.h"

#include <stdexcept>

#include "framework/model/param_binding.h"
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

Context BlockHarness::context(double t, bool for_init, Access access) {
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
  layout_hybrid();
  const bool x_mut = for_init || access == Access::Crossing;
  return Context(t, in_ptr_.data(), in_width_.data(), out_ptr_.data(), out_width_.data(),
                 x_.data(), dx_.data(), x_mut ? x_.data() : nullptr, &view_,
                 for_init ? Access::Initialize : access);
}

void BlockHarness::layout_hybrid() {
  auto width = [&](const Width& w) { return w.same_as_input >= 0 ? in_width_[w.same_as_input] : w.fixed; };
  std::vector<int> mode_w, zc_w, xd_w;
  for (const auto& m : block_->modes_decl()) mode_w.push_back(width(m.width));
  for (const auto& z : block_->zero_crossings_decl()) zc_w.push_back(width(z.width));
  for (const auto& d : block_->discrete_states()) xd_w.push_back(width(d.width));
  if (mode_w != mode_width_ || modes_.empty()) {
    mode_width_ = mode_w;
    mode_at_.clear();
    modes_.clear();
    for (size_t k = 0; k < mode_w.size(); ++k) {
      mode_at_.push_back(static_cast<int>(modes_.size()));
      modes_.insert(modes_.end(), mode_w[k], block_->modes_decl()[k].initial);
    }
  }
  if (zc_w != zc_width_ || zc_.empty()) {
    zc_width_ = zc_w;
    zc_at_.clear();
    int n = 0;
    for (int w : zc_w) zc_at_.push_back(n), n += w;
    zc_.assign(n, 0.0);
    crossed_.assign(n, 0);
  }
  if (xd_w != xd_width_ || xd_.empty()) {
    xd_width_ = xd_w;
    xd_at_.clear();
    xd_.clear();
    for (size_t k = 0; k < xd_w.size(); ++k) {
      xd_at_.push_back(static_cast<int>(xd_.size()));
      xd_.insert(xd_.end(), xd_w[k], block_->discrete_states()[k].initial);
    }
    xd_next_ = xd_;
  }
  // Never empty vectors' data(): keep one spare element so the pointers are valid.
  if (modes_.empty()) modes_.push_back(0);
  if (zc_.empty()) zc_.push_back(0), crossed_.push_back(0);
  if (xd_.empty()) xd_.push_back(0), xd_next_ = xd_;
  view_ = {modes_.data(), mode_at_.data(), mode_width_.data(), zc_.data(), zc_at_.data(), zc_width_.data(),
           crossed_.data(), xd_.data(), xd_next_.data(), xd_at_.data(), xd_width_.data()};
}

void BlockHarness::follow(double t) {
  if (follow_modes_ && !block_->modes_decl().empty()) block_->update_modes(context(t, false, Access::Modes));
}

int BlockHarness::find_decl(const std::string& name, const char* what) const {
  auto index = [&](const auto& decls) {
    for (size_t k = 0; k < decls.size(); ++k)
      if (decls[k].name == name) return static_cast<int>(k);
    return -1;
  };
  int k = std::string(what) == "mode"      ? index(block_->modes_decl())
          : std::string(what) == "surface" ? index(block_->zero_crossings_decl())
                                           : index(block_->discrete_states());
  if (k < 0) throw std::invalid_argument(std::string("no ") + what + " '" + name + "'");
  return k;
}

int BlockHarness::mode(const std::string& name, int i) {
  context(0, false);
  return modes_.at(mode_at_[find_decl(name, "mode")] + i);
}

void BlockHarness::set_mode(const std::string& name, int value, int i) {
  context(0, false);
  modes_.at(mode_at_[find_decl(name, "mode")] + i) = value;
}

void BlockHarness::update_modes(double t) { block_->update_modes(context(t, false, Access::Modes)); }

std::vector<double> BlockHarness::zero_crossings(double t) {
  follow(t);
  block_->outputs(context(t, false));
  block_->zero_crossings(context(t, false, Access::ZeroCrossings));
  int n = 0;
  for (int w : zc_width_) n += w;
  return {zc_.begin(), zc_.begin() + n};
}

double BlockHarness::zero_crossing(const std::string& surface, int i) {
  return zc_.at(zc_at_[find_decl(surface, "surface")] + i);
}

void BlockHarness::set_crossing(const std::string& surface, int direction, int i) {
  context(0, false);
  crossed_.at(zc_at_[find_decl(surface, "surface")] + i) = static_cast<signed char>(direction);
}

void BlockHarness::clear_crossings() { std::fill(crossed_.begin(), crossed_.end(), 0); }

void BlockHarness::on_crossing(double t) { block_->on_crossing(context(t, false, Access::Crossing)); }

double BlockHarness::discrete_state(const std::string& name, int i) {
  context(0, false);
  return xd_.at(xd_at_[find_decl(name, "discrete state")] + i);
}

void BlockHarness::set_discrete_state(const std::string& name, double value, int i) {
  context(0, false);
  xd_.at(xd_at_[find_decl(name, "discrete state")] + i) = value;
}

void BlockHarness::sample_hit(double t) {
  block_->outputs(context(t, false));
  xd_next_ = xd_;
  layout_hybrid();  // the view must point at the copy
  block_->update(context(t, false, Access::Update));
  xd_ = xd_next_;
  layout_hybrid();
}

void BlockHarness::initialize(double t) { block_->initialize(context(t, true)); }

void BlockHarness::compute_outputs(double t) {
  follow(t);
  block_->outputs(context(t, false));
}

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
  follow(t);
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

BlockHarness::LocalPartials BlockHarness::partials(double t) {
  follow(t);
  Context c = context(t, false);
  block_->outputs(c);
  LocalPartials lp;
  std::vector<int> out_row, in_col;
  for (int w : out_width_) out_row.push_back(lp.ny), lp.ny += w;
  for (int w : in_width_) in_col.push_back(lp.nu), lp.nu += w;
  lp.nx = block_->num_states();
  lp.values.assign(static_cast<size_t>(lp.ny + lp.nx) * (lp.nu + lp.nx), 0.0);
  block_->partials(c, Partials(lp.values.data(), lp.nu + lp.nx, out_row.data(), in_col.data(), lp.ny, lp.nu));
  return lp;
}

std::vector<double> BlockHarness::evaluate_flat(double t) {
  std::vector<double> dx = derivatives(t);
  std::vector<double> flat;
  for (const auto& o : out_values_) flat.insert(flat.end(), o.begin(), o.end());
  flat.insert(flat.end(), dx.begin(), dx.end());
  return flat;
}

}  // namespace blocksim::testing
