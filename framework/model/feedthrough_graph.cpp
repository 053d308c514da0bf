#include "framework/model/feedthrough_graph.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/topological_sort.hpp>
#include <iterator>

namespace blocksim {
namespace {
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
}

FeedthroughGraph::FeedthroughGraph(const Diagram& diagram) {
  const auto& blocks = diagram.blocks();
  int nout = 0, nin = 0;
  for (size_t b = 0; b < blocks.size(); ++b) {
    out_first_.push_back(nout);
    in_first_.push_back(nin);
    const Block& block = *blocks[b].block;
    for (size_t p = 0; p < block.outputs_decl().size(); ++p)
      output_port_.push_back({static_cast<int>(b), static_cast<int>(p)});
    nout += static_cast<int>(block.outputs_decl().size());
    nin += static_cast<int>(block.inputs().size());
  }
  out_first_.push_back(nout);
  in_first_.push_back(nin);

  source_.assign(nin, -1);
  for (const auto& c : diagram.connections())
    source_[global_input(c.to)] = global_output(c.from);

  succ_.assign(nout, {});
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    for (size_t o = 0; o < block.outputs_decl().size(); ++o)
      for (size_t i = 0; i < block.inputs().size(); ++i) {
        int src = source_[in_first_[b] + i];
        if (src >= 0 && block.feeds_through(static_cast<int>(o), static_cast<int>(i)))
          succ_[src].push_back(out_first_[b] + static_cast<int>(o));
      }
  }
}

namespace {
Graph to_boost(const std::vector<std::vector<int>>& succ) {
  Graph g(succ.size());
  for (size_t a = 0; a < succ.size(); ++a)
    for (int b : succ[a]) boost::add_edge(a, b, g);
  return g;
}
}  // namespace

std::vector<std::vector<int>> FeedthroughGraph::loops() const {
  Graph g = to_boost(succ_);
  std::vector<int> component(num_outputs());
  int n = boost::strong_components(g, component.data());
  std::vector<std::vector<int>> members(n);
  for (int v = 0; v < num_outputs(); ++v) members[component[v]].push_back(v);
  std::vector<std::vector<int>> result;
  for (auto& m : members) {
    bool self_loop = m.size() == 1 && std::find(succ_[m[0]].begin(), succ_[m[0]].end(), m[0]) !=
                                          succ_[m[0]].end();
    if (m.size() > 1 || self_loop) result.push_back(m);
  }
  return result;
}

std::vector<int> FeedthroughGraph::topological_order() const {
  Graph g = to_boost(succ_);
  std::vector<Graph::vertex_descriptor> reversed;
  boost::topological_sort(g, std::back_inserter(reversed));  // reverse topological order
  return std::vector<int>(reversed.rbegin(), reversed.rend());
}

}  // namespace blocksim
