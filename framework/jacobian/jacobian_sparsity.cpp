#include "framework/jacobian/jacobian_sparsity.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "framework/model/compiled_model.h"
#include "framework/model/feedthrough_graph.h"

namespace blocksim {

SparsityPattern jacobian_sparsity(const CompiledModel& model) {
  const Diagram& d = model.diagram();
  const auto& blocks = d.blocks();
  const int nb = static_cast<int>(blocks.size());
  FeedthroughGraph g(d);

  // The state layout of compile(): block by block, in diagram order.
  std::vector<int> x_first(nb + 1, 0);
  for (int b = 0; b < nb; ++b) x_first[b + 1] = x_first[b] + blocks[b].block->num_states();
  const int n = x_first[nb];
  assert(n == model.num_states());

  // Blocks with states that read each output (CSR over global outputs).
  std::vector<int> reader_start(g.num_outputs() + 1, 0), readers;
  const auto& source = g.input_sources();
  for (int b = 0; b < nb; ++b)
    if (blocks[b].block->num_states() > 0)
      for (int i = g.input_first(b); i < g.input_first(b + 1); ++i)
        if (source[i] >= 0) ++reader_start[source[i] + 1];
  for (int o = 0; o < g.num_outputs(); ++o) reader_start[o + 1] += reader_start[o];
  readers.resize(reader_start.back());
  {
    std::vector<int> next(reader_start.begin(), reader_start.end() - 1);
    for (int b = 0; b < nb; ++b)
      if (blocks[b].block->num_states() > 0)
        for (int i = g.input_first(b); i < g.input_first(b + 1); ++i)
          if (source[i] >= 0) readers[next[source[i]]++] = b;
  }

  // For each block with states: every output reachable from its outputs along
  // feedthrough edges (a search per block; stamps avoid clearing the marks), and the
  // blocks with states that read any of them. A cycle (an algebraic loop, when the
  // compiler allows one) ends the search like any visited output.
  SparsityPattern p;
  p.n = n;
  p.col_start.assign(n + 1, 0);
  std::vector<int> output_stamp(g.num_outputs(), -1), block_stamp(nb, -1);
  std::vector<int> stack, row_blocks;
  const auto& succ = g.successors();
  for (int b = 0; b < nb; ++b) {
    if (blocks[b].block->num_states() == 0) continue;
    row_blocks.assign(1, b);
    block_stamp[b] = b;
    stack.clear();
    for (int o = g.output_first(b); o < g.output_first(b + 1); ++o) {
      output_stamp[o] = b;
      stack.push_back(o);
    }
    while (!stack.empty()) {
      int o = stack.back();
      stack.pop_back();
      for (int k = reader_start[o]; k < reader_start[o + 1]; ++k)
        if (block_stamp[readers[k]] != b) {
          block_stamp[readers[k]] = b;
          row_blocks.push_back(readers[k]);
        }
      for (int s : succ[o])
        if (output_stamp[s] != b) {
          output_stamp[s] = b;
          stack.push_back(s);
        }
    }
    std::sort(row_blocks.begin(), row_blocks.end());
    // Every state of b gets the same rows: every state of every block in row_blocks.
    for (int col = x_first[b]; col < x_first[b + 1]; ++col) {
      for (int rb : row_blocks)
        for (int r = x_first[rb]; r < x_first[rb + 1]; ++r) p.rows.push_back(r);
      p.col_start[col + 1] = static_cast<int>(p.rows.size());
    }
  }
  return p;
}

}  // namespace blocksim
