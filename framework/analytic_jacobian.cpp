#include "framework/analytic_jacobian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/compiled_model.h"

namespace blocksim {

std::vector<char> AnalyticJacobian::needs_partials(const CompiledModel& m) {
  const auto& blocks = m.diagram_.blocks();
  const size_t nb = blocks.size();
  const auto& h = m.hybrid_;
  // Backwards from the blocks with states, through the blocks feeding their inputs.
  std::vector<char> reaches(nb, 0);
  std::vector<int> stack;
  for (int b : m.state_blocks_) reaches[b] = 1, stack.push_back(b);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    const int i0 = m.slots_[b].in_first;
    for (size_t i = 0; i < blocks[b].block->inputs().size(); ++i) {
      const int src = m.diagram_block_of_output(h.input_source[i0 + i]);
      if (!reaches[src]) reaches[src] = 1, stack.push_back(src);
    }
  }
  std::vector<char> needs(nb, 0);
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const bool zero_sensitivity =
        (block.inputs().empty() && block.num_states() == 0) || h.rate_index[b] >= 0;
    needs[b] = reaches[b] && !zero_sensitivity;
  }
  return needs;
}

std::string AnalyticJacobian::unavailable_reason(const CompiledModel& m) {
  if (m.num_algebraic() > 0)
    return "the diagram has algebraic loops (solved by IDA, which keeps finite differences)";
  const std::vector<char> needs = needs_partials(m);
  const auto& blocks = m.diagram_.blocks();
  for (size_t b = 0; b < blocks.size(); ++b)
    if (needs[b] && !blocks[b].block->provides_partials())
      return "block '" + blocks[b].path + "' (" + blocks[b].type + ") provides no partial derivatives";
  return "";
}

AnalyticJacobian::AnalyticJacobian(CompiledModel& m, SparsityPattern pattern)
    : model_(m), pattern_(std::move(pattern)), colouring_(colour_columns(pattern_)) {
  if (std::string why = unavailable_reason(m); !why.empty())
    throw std::logic_error("AnalyticJacobian: " + why);
  const auto& blocks = m.diagram_.blocks();
  const size_t nb = blocks.size();
  const std::vector<char> needs = needs_partials(m);
  active_.assign(nb, 0);
  mat_at_.assign(nb, 0);
  cols_.assign(nb, 0);
  ny_.assign(nb, 0);
  nu_.assign(nb, 0);
  out_row_.assign(m.out_width_.size(), 0);
  in_col_.assign(m.in_width_.size(), 0);
  in_off_.assign(m.in_width_.size(), 0);
  for (size_t i = 0; i < m.in_ptr_.size(); ++i)
    in_off_[i] = static_cast<int>(m.in_ptr_[i] - m.signals_.data());
  ft_start_.assign(m.out_width_.size() + 1, 0);
  size_t total = 0;
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const auto& slot = m.slots_[b];
    const int n_out = static_cast<int>(block.outputs_decl().size());
    const int n_in = static_cast<int>(block.inputs().size());
    for (int o = 0; o < n_out; ++o) {
      out_row_[slot.out_first + o] = ny_[b];
      ny_[b] += m.out_width_[slot.out_first + o];
    }
    for (int i = 0; i < n_in; ++i) {
      in_col_[slot.in_first + i] = nu_[b];
      nu_[b] += m.in_width_[slot.in_first + i];
    }
    for (int o = 0; o < n_out; ++o) {
      for (int i = 0; i < n_in; ++i)
        if (block.feeds_through(o, i)) ft_in_.push_back(i);
      ft_start_[slot.out_first + o + 1] = static_cast<int>(ft_in_.size());
    }
    if (!needs[b]) continue;
    active_[b] = 1;
    cols_[b] = nu_[b] + block.num_states();
    mat_at_[b] = static_cast<int>(total);
    total += static_cast<size_t>(ny_[b] + block.num_states()) * cols_[b];
  }
  mat_.assign(total, 0.0);
  tangent_.assign(m.signals_.size(), 0.0);
  seed_.assign(m.num_states(), 0.0);
  dtangent_.assign(m.num_states(), 0.0);
}

bool AnalyticJacobian::evaluate(double t, const double* x, double* values) {
  if (!model_.compute_outputs(t, x)) return false;
  std::fill(mat_.begin(), mat_.end(), 0.0);
  const auto& blocks = model_.diagram_.blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (!active_[b]) continue;
    const auto& slot = model_.slots_[b];
    Partials p(mat_.data() + mat_at_[b], cols_[b], out_row_.data() + slot.out_first,
               in_col_.data() + slot.in_first, ny_[b], nu_[b]);
    slot.block->partials(model_.context(slot, t, x, nullptr), p);
  }
  if (!std::all_of(mat_.begin(), mat_.end(), [](double v) { return std::isfinite(v); })) return false;

  const int* cols = colouring_.columns.data();
  for (int c = 0; c < colouring_.colours; ++c) {
    const int* first = cols + colouring_.group_start[c];
    const int* last = cols + colouring_.group_start[c + 1];
    for (const int* j = first; j != last; ++j) seed_[*j] = 1.0;
    sweep_outputs();
    sweep_derivatives();
    for (const int* j = first; j != last; ++j) {
      seed_[*j] = 0.0;
      for (int k = pattern_.col_start[*j]; k < pattern_.col_start[*j + 1]; ++k)
        values[k] = dtangent_[pattern_.rows[k]];
    }
  }
  return true;
}

// The tangent of every output of every active block, in the outputs order. A block
// evaluated more than once (outputs at different depths) recomputes all its
// outputs' tangents each time, as its values: the last evaluation before a reader
// has the inputs that output needs, exactly as for the values.
void AnalyticJacobian::sweep_outputs() {
  const CompiledModel& m = model_;
  double* tan = tangent_.data();
  for (int b : m.hybrid_.continuous_order) {
    if (!active_[b]) continue;
    const auto& slot = m.slots_[b];
    const int n_out = static_cast<int>(slot.block->outputs_decl().size());
    const int nx = slot.block->num_states();
    const double* mat = mat_.data() + mat_at_[b];
    const double* seed = seed_.data() + slot.x_offset;
    const int cols = cols_[b];
    for (int o = 0; o < n_out; ++o) {
      const int go = slot.out_first + o;
      const int row0 = out_row_[go];
      for (int e = 0; e < m.out_width_[go]; ++e) {
        const double* row = mat + static_cast<size_t>(row0 + e) * cols;
        double acc = 0.0;
        for (int f = ft_start_[go]; f < ft_start_[go + 1]; ++f) {
          const int gi = slot.in_first + ft_in_[f];
          const double* in_tan = tan + in_off_[gi];
          const double* r = row + in_col_[gi];
          for (int j = 0; j < m.in_width_[gi]; ++j) acc += r[j] * in_tan[j];
        }
        for (int k = 0; k < nx; ++k) acc += row[nu_[b] + k] * seed[k];
        tan[m.out_offset_[go] + e] = acc;
      }
    }
  }
}

void AnalyticJacobian::sweep_derivatives() {
  const CompiledModel& m = model_;
  const double* tan = tangent_.data();
  for (int b : m.state_blocks_) {
    const auto& slot = m.slots_[b];
    const int n_in = static_cast<int>(slot.block->inputs().size());
    const int nx = slot.block->num_states();
    const double* mat = mat_.data() + mat_at_[b];
    const double* seed = seed_.data() + slot.x_offset;
    const int cols = cols_[b];
    for (int s = 0; s < nx; ++s) {
      const double* row = mat + static_cast<size_t>(ny_[b] + s) * cols;
      double acc = 0.0;
      for (int i = 0; i < n_in; ++i) {
        const int gi = slot.in_first + i;
        const double* in_tan = tan + in_off_[gi];
        const double* r = row + in_col_[gi];
        for (int j = 0; j < m.in_width_[gi]; ++j) acc += r[j] * in_tan[j];
      }
      for (int k = 0; k < nx; ++k) acc += row[nu_[b] + k] * seed[k];
      dtangent_[slot.x_offset + s] = acc;
    }
  }
}

}  // namespace blocksim
