#include "framework/model/tearing.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace blocksim {
namespace {

// The component as a local graph: vertices 0..k-1, edges inside the component only.
struct Local {
  std::vector<int> global;              // local -> global vertex
  std::vector<std::vector<int>> succ;   // local successors
  std::vector<int> in_degree, out_degree;
  std::vector<bool> self_edge;
};

Local localise(const std::vector<std::vector<int>>& successors, const std::vector<int>& component) {
  Local l;
  l.global = component;
  std::sort(l.global.begin(), l.global.end());
  const int k = static_cast<int>(l.global.size());
  auto local_of = [&](int v) {
    auto it = std::lower_bound(l.global.begin(), l.global.end(), v);
    return it != l.global.end() && *it == v ? static_cast<int>(it - l.global.begin()) : -1;
  };
  l.succ.assign(k, {});
  l.in_degree.assign(k, 0);
  l.out_degree.assign(k, 0);
  l.self_edge.assign(k, false);
  for (int a = 0; a < k; ++a)
    for (int gb : successors[l.global[a]]) {
      int b = local_of(gb);
      if (b < 0) continue;
      l.succ[a].push_back(b);
      ++l.out_degree[a];
      ++l.in_degree[b];
      if (a == b) l.self_edge[a] = true;
    }
  return l;
}

// Kahn's algorithm on the vertices not removed; removing a vertex stands for
// removing its out-edges (a vertex with no out-edge lies on no cycle).
bool acyclic_without(const Local& l, const std::vector<bool>& removed, std::vector<int>& indegree,
                     std::vector<int>& queue) {
  const int k = static_cast<int>(l.succ.size());
  indegree.assign(k, 0);
  int alive = 0;
  for (int a = 0; a < k; ++a) {
    if (removed[a]) continue;
    ++alive;
    for (int b : l.succ[a])
      if (!removed[b]) ++indegree[b];
  }
  queue.clear();
  for (int a = 0; a < k; ++a)
    if (!removed[a] && indegree[a] == 0) queue.push_back(a);
  int seen = 0;
  for (size_t q = 0; q < queue.size(); ++q) {
    ++seen;
    for (int b : l.succ[queue[q]])
      if (!removed[b] && --indegree[b] == 0) queue.push_back(b);
  }
  return seen == alive;
}

std::vector<int> exact(const Local& l, const std::vector<int>& weight) {
  const int k = static_cast<int>(l.succ.size());
  std::vector<bool> removed(k);
  std::vector<int> indegree, queue;
  std::uint32_t best = 0;
  long best_weight = std::numeric_limits<long>::max();
  int best_count = 0;
  long best_score = -1;
  for (std::uint32_t mask = 1; mask < (1u << k); ++mask) {
    long w = 0, score = 0;
    int count = 0;
    for (int a = 0; a < k; ++a) {
      removed[a] = (mask >> a) & 1u;
      if (removed[a]) {
        w += weight[l.global[a]];
        score += static_cast<long>(l.in_degree[a]) * l.out_degree[a];
        ++count;
      }
    }
    if (w > best_weight || (w == best_weight && count > best_count) ||
        (w == best_weight && count == best_count && score <= best_score))
      continue;  // equal on all three: the earlier mask (earlier ports) stays
    if (!acyclic_without(l, removed, indegree, queue)) continue;
    best = mask, best_weight = w, best_count = count, best_score = score;
  }
  std::vector<int> torn;
  for (int a = 0; a < k; ++a)
    if ((best >> a) & 1u) torn.push_back(l.global[a]);
  return torn;
}

std::vector<int> greedy(const Local& l, const std::vector<int>& weight) {
  const int k = static_cast<int>(l.succ.size());
  std::vector<std::vector<int>> pred(k);
  for (int a = 0; a < k; ++a)
    for (int b : l.succ[a]) pred[b].push_back(a);
  std::vector<bool> gone(k, false);  // torn or on no remaining cycle
  std::vector<int> chosen;
  for (;;) {
    // Drop vertices with no in- or no out-edge among the remaining ones, to a fixed point.
    std::vector<int> in(k, 0), out(k, 0);
    for (int a = 0; a < k; ++a)
      if (!gone[a])
        for (int b : l.succ[a])
          if (!gone[b]) ++out[a], ++in[b];
    std::vector<int> queue;
    for (int a = 0; a < k; ++a)
      if (!gone[a] && (in[a] == 0 || out[a] == 0)) queue.push_back(a), gone[a] = true;
    for (size_t q = 0; q < queue.size(); ++q) {
      int a = queue[q];
      for (int b : l.succ[a])
        if (!gone[b] && --in[b] == 0) queue.push_back(b), gone[b] = true;
      for (int p : pred[a])
        if (!gone[p] && --out[p] == 0) queue.push_back(p), gone[p] = true;
    }
    int pick = -1;
    double pick_score = -1;
    for (int a = 0; a < k && pick < 0; ++a)
      if (!gone[a] && l.self_edge[a]) pick = a;
    if (pick < 0)
      for (int a = 0; a < k; ++a) {
        if (gone[a]) continue;
        double score = static_cast<double>(in[a]) * out[a] / std::max(1, weight[l.global[a]]);
        if (score > pick_score) pick = a, pick_score = score;
      }
    if (pick < 0) break;  // nothing left on a cycle
    chosen.push_back(pick);
    gone[pick] = true;
  }
  // Make the set minimal: a chosen vertex whose cut is not needed given the others goes.
  std::vector<bool> removed(k, false);
  for (int a : chosen) removed[a] = true;
  std::vector<int> indegree, queue;
  for (auto it = chosen.rbegin(); it != chosen.rend(); ++it) {
    removed[*it] = false;
    if (!acyclic_without(l, removed, indegree, queue)) removed[*it] = true;
  }
  std::vector<int> torn;
  for (int a = 0; a < k; ++a)
    if (removed[a]) torn.push_back(l.global[a]);
  return torn;
}

}  // namespace

std::vector<int> choose_tearing(const std::vector<std::vector<int>>& successors,
                                const std::vector<int>& component, const std::vector<int>& weight) {
  Local l = localise(successors, component);
  return static_cast<int>(l.succ.size()) <= kExactTearingPorts ? exact(l, weight) : greedy(l, weight);
}

bool breaks_every_cycle(const std::vector<std::vector<int>>& successors, const std::vector<int>& component,
                        const std::vector<int>& torn) {
  Local l = localise(successors, component);
  std::vector<bool> removed(l.succ.size(), false);
  for (int v : torn) {
    auto it = std::lower_bound(l.global.begin(), l.global.end(), v);
    if (it != l.global.end() && *it == v) removed[static_cast<size_t>(it - l.global.begin())] = true;
  }
  std::vector<int> indegree, queue;
  return acyclic_without(l, removed, indegree, queue);
}

}  // namespace blocksim
