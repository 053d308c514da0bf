#include "framework/jacobian/analytic_jacobian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/model/compiled_model.h"

namespace blocksim {

std::vector<char> AnalyticJacobian::needs_partials(const CompiledModel& m) {
  const auto& blocks = m.diagram_.blocks();
  const size_t nb = blocks.size();
  const ModelLayout& L = *m.L_;
  const HybridLayout& h = L.hybrid;
  // Backwards from the blocks with states, through the blocks feeding their inputs.
  std::vector<char> reaches(nb, 0);
  std::vector<int> stack;
  for (int b : L.state_blocks) reaches[b] = 1, stack.push_back(b);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    const int i0 = m.slots_[b].in_first;
    for (size_t i = 0; i < blocks[b].block->inputs().size(); ++i) {
      const int src = L.diagram_block_of_output(h.input_source[i0 + i]);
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
  const ModelLayout& L = *m.L_;
  out_row_.assign(L.out_width.size(), 0);
  in_col_.assign(L.in_width.size(), 0);
  size_t total = 0;
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const auto& slot = m.slots_[b];
    for (size_t o = 0; o < block.outputs_decl().size(); ++o) {
      out_row_[slot.out_first + o] = ny_[b];
      ny_[b] += L.out_width[slot.out_first + o];
    }
    for (size_t i = 0; i < block.inputs().size(); ++i) {
      in_col_[slot.in_first + i] = nu_[b];
      nu_[b] += L.in_width[slot.in_first + i];
    }
    if (!needs[b]) continue;
    active_[b] = 1;
    cols_[b] = nu_[b] + block.num_states();
    mat_at_[b] = static_cast<int>(total);
    total += static_cast<size_t>(ny_[b] + block.num_states()) * cols_[b];
  }
  mat_.assign(total, 0.0);
  const int n_signals = L.num_signals;
  seed_at_ = n_signals;
  dx_at_ = n_signals + m.num_states();
  tangent_.assign(static_cast<size_t>(n_signals) + 2 * static_cast<size_t>(m.num_states()), 0.0);

  // Output rows in the outputs order: each reads the inputs it feeds through from.
  std::vector<int> inputs;
  for (int b : L.hybrid.continuous_order) {
    if (!active_[b]) continue;
    const Block& block = *blocks[b].block;
    const auto& slot = m.slots_[b];
    for (int o = 0; o < static_cast<int>(block.outputs_decl().size()); ++o) {
      inputs.clear();
      for (int i = 0; i < static_cast<int>(block.inputs().size()); ++i)
        if (block.feeds_through(o, i)) inputs.push_back(i);
      const int go = slot.out_first + o;
      for (int e = 0; e < L.out_width[go]; ++e)
        add_row(out_rows_, out_terms_, L.out_offset[go] + e, b, out_row_[go] + e, inputs, slot.x_offset);
    }
  }
  // State rows: every input and state of the block.
  for (int b : L.state_blocks) {
    const Block& block = *blocks[b].block;
    const auto& slot = m.slots_[b];
    inputs.clear();
    for (int i = 0; i < static_cast<int>(block.inputs().size()); ++i) inputs.push_back(i);
    for (int k = 0; k < block.num_states(); ++k)
      add_row(dx_rows_, dx_terms_, dx_at_ + slot.x_offset + k, b, ny_[b] + k, inputs, slot.x_offset);
  }
}

void AnalyticJacobian::add_row(std::vector<Row>& rows, std::vector<Term>& terms, int dst, int b, int row,
                               const std::vector<int>& inputs, int x_offset) {
  const CompiledModel& m = model_;
  const auto& slot = m.slots_[b];
  const int base = mat_at_[b] + row * cols_[b];
  for (int i : inputs) {
    const int gi = slot.in_first + i;
    const int src = m.L_->in_offset[gi];
    for (int j = 0; j < m.L_->in_width[gi]; ++j) terms.push_back({base + in_col_[gi] + j, src + j});
  }
  for (int k = 0; k < slot.block->num_states(); ++k) terms.push_back({base + nu_[b] + k, seed_at_ + x_offset + k});
  rows.push_back({dst, static_cast<int>(terms.size())});
}

bool AnalyticJacobian::evaluate(double t, const double* x, double* values) {
  if (!model_.compute_outputs(t, x)) return false;
  std::fill(mat_.begin(), mat_.end(), 0.0);
  const auto& blocks = model_.diagram_.blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    // A sleeping conditional subsystem's outputs hold and its states freeze: its
    // partials stay zero, so are its rows and the sensitivities through it.
    if (!active_[b] || model_.dormant(static_cast<int>(b))) continue;
    const auto& slot = model_.slots_[b];
    Partials p(mat_.data() + mat_at_[b], cols_[b], out_row_.data() + slot.out_first,
               in_col_.data() + slot.in_first, ny_[b], nu_[b]);
    slot.block->partials(model_.context(slot, t, x, nullptr), p);
  }
  if (!std::all_of(mat_.begin(), mat_.end(), [](double v) { return std::isfinite(v); })) return false;

  double* tan = tangent_.data();
  double* seed = tan + seed_at_;
  const double* dtan = tan + dx_at_;
  const int* cols = colouring_.columns.data();
  for (int c = 0; c < colouring_.colours; ++c) {
    const int* first = cols + colouring_.group_start[c];
    const int* last = cols + colouring_.group_start[c + 1];
    for (const int* j = first; j != last; ++j) seed[*j] = 1.0;
    sweep(out_rows_, out_terms_, mat_.data(), tan);
    sweep(dx_rows_, dx_terms_, mat_.data(), tan);
    for (const int* j = first; j != last; ++j) {
      seed[*j] = 0.0;
      for (int k = pattern_.col_start[*j]; k < pattern_.col_start[*j + 1]; ++k)
        values[k] = dtan[pattern_.rows[k]];
    }
  }
  return true;
}

// Rows in order, so that a tangent is written before the rows that read it. A block
// evaluated more than once (outputs at different depths) has every output's rows at
// each evaluation, as its values: the last one before a reader has the inputs that
// output needs.
void AnalyticJacobian::sweep(const std::vector<Row>& rows, const std::vector<Term>& terms, const double* mat,
                             double* tan) {
  const Term* term = terms.data();
  for (const Row& r : rows) {
    double acc = 0.0;
    for (const Term* end = terms.data() + r.term_end; term != end; ++term) acc += mat[term->m] * tan[term->src];
    tan[r.dst] = acc;
  }
}

}  // namespace blocksim
