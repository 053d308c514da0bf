// Tearing of algebraic loops. An algebraic loop is a strong component of the
// port-level feedthrough graph (framework/model/feedthrough_graph.h). Tearing picks a few
// of its output ports, the tearing signals, whose consumers read a guess z instead
// of the computed value; without the edges out of the torn ports the component is
// acyclic, so one sorted pass computes every output from (t, x, z), and the loop
// becomes the algebraic equations g(t, x, z) - z = 0, one unknown per element of a
// torn signal, that IDA solves together with the states.
//
// The choice is a minimum-weight feedback vertex set of the component, the weight of
// a port being its width (the unknowns it costs):
// - components of up to kExactTearingPorts ports: exactly, by trying every subset
//   (2^12 acyclicity tests at most, microseconds). Among subsets of equal weight the
//   one with fewer ports wins, then the one whose ports cut the most cycles (largest
//   sum of in-degree x out-degree within the component), then the earliest ports;
// - larger components: greedily. Ports on no remaining cycle (no in- or no out-edge
//   among the ports still in play) are dropped repeatedly; a port with a self-edge is
//   taken at once; otherwise the one with the largest in x out degree per unit of
//   width is taken. Finally every chosen port whose removal from the set keeps the
//   component acyclic is dropped again (latest first), so the set is minimal, if
//   not minimum.
#pragma once

#include <vector>

namespace blocksim {

inline constexpr int kExactTearingPorts = 12;

// `successors[v]`: the vertices fed directly by v (the whole graph); `component`: the
// vertices of one strong component; `weight[v]`: v's width. Returns the torn vertices
// of the component, ascending. Removing their out-edges leaves the component acyclic.
std::vector<int> choose_tearing(const std::vector<std::vector<int>>& successors,
                                const std::vector<int>& component, const std::vector<int>& weight);

// True when the component is acyclic once the out-edges of `torn` are removed.
bool breaks_every_cycle(const std::vector<std::vector<int>>& successors, const std::vector<int>& component,
                        const std::vector<int>& torn);

}  // namespace blocksim
