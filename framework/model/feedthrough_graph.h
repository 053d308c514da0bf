// The port-level direct-feedthrough graph of a diagram (Boost.Graph): one vertex per
// output port, an edge a -> b when output b's block computes b directly from an input
// fed by a. Its topological order is the execution order; its strong components with
// more than one vertex (or a self-edge) are algebraic loops.
#pragma once

#include <vector>

#include "framework/model/diagram.h"

namespace blocksim {

class FeedthroughGraph {
 public:
  // `source_of_input[g]` is the global output feeding global input g, or -1.
  explicit FeedthroughGraph(const Diagram& diagram);

  int num_outputs() const { return static_cast<int>(output_port_.size()); }
  PortRef output_port(int global) const { return output_port_[global]; }
  int global_output(PortRef p) const { return out_first_[p.block] + p.port; }
  int global_input(PortRef p) const { return in_first_[p.block] + p.port; }
  int input_first(int block) const { return in_first_[block]; }
  int output_first(int block) const { return out_first_[block]; }
  int num_inputs() const { return in_first_.empty() ? 0 : in_first_.back(); }

  // Sources per global input (-1 when unconnected).
  const std::vector<int>& input_sources() const { return source_; }

  // Loops as lists of global outputs; empty when the graph is acyclic.
  std::vector<std::vector<int>> loops() const;
  // Global outputs in an order where every output comes after those it depends on.
  // Precondition: no loops.
  std::vector<int> topological_order() const;
  // Consumers: global outputs that depend directly on global output g.
  const std::vector<std::vector<int>>& successors() const { return succ_; }
  // Removes the edges out of these outputs: they are torn (framework/model/tearing.h), their
  // consumers read a guess instead.
  void cut(const std::vector<int>& outputs) {
    for (int o : outputs) succ_[o].clear();
  }

 private:
  std::vector<PortRef> output_port_;
  std::vector<int> out_first_;  // per block, plus one past the end
  std::vector<int> in_first_;
  std::vector<int> source_;
  std::vector<std::vector<int>> succ_;
};

}  // namespace blocksim
