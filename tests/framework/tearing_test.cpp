// Tearing: the chosen ports break every cycle of the component, and there are few of
// them (the minimum, weighted by width, for small components).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "framework/model/tearing.h"

namespace blocksim {
namespace tearing_test {

using ::testing::ElementsAre;

using Graph = std::vector<std::vector<int>>;

std::vector<int> all(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

std::vector<int> ones(int n) { return std::vector<int>(n, 1); }

TEST(Tearing, ACycleNeedsOnePort) {
  Graph g{{1}, {2}, {0}};
  auto torn = choose_tearing(g, all(3), ones(3));
  ASSERT_EQ(torn.size(), 1u);
  EXPECT_TRUE(breaks_every_cycle(g, all(3), torn));
  EXPECT_FALSE(breaks_every_cycle(g, all(3), {}));
}

TEST(Tearing, TwoCyclesThroughOnePortTearThatPort) {
  // 0 -> 1 -> 0 and 0 -> 2 -> 0: only port 0 is on both.
  Graph g{{1, 2}, {0}, {0}};
  EXPECT_THAT(choose_tearing(g, all(3), ones(3)), ElementsAre(0));
}

TEST(Tearing, SelfEdgeIsTorn) {
  Graph g{{0}};
  EXPECT_THAT(choose_tearing(g, {0}, ones(1)), ElementsAre(0));
}

TEST(Tearing, WidthWeighsTheChoice) {
  // A two-cycle 0 <-> 1 where port 0 is 3 wide: tearing port 1 costs one unknown.
  Graph g{{1}, {0}};
  EXPECT_THAT(choose_tearing(g, all(2), {3, 1}), ElementsAre(1));
  EXPECT_THAT(choose_tearing(g, all(2), {1, 3}), ElementsAre(0));
}

TEST(Tearing, EdgesLeavingTheComponentAreIgnored) {
  // Component {1, 2} inside a larger graph; 0 feeds it, 3 is fed by it.
  Graph g{{1}, {2, 3}, {1}, {}};
  auto torn = choose_tearing(g, {1, 2}, ones(4));
  ASSERT_EQ(torn.size(), 1u);
  EXPECT_TRUE(torn[0] == 1 || torn[0] == 2);
}

TEST(Tearing, ExactMinimumOnTwoDisjointCyclesJoinedByAnEdge) {
  // Cycles 0-1-2 and 3-4-5, joined into one component by 2 -> 3 and 5 -> 0. No port
  // lies on both small cycles, so two are needed (one of each also breaks the big one).
  Graph g{{1}, {2}, {0, 3}, {4}, {5}, {3, 0}};
  auto torn = choose_tearing(g, all(6), ones(6));
  EXPECT_EQ(torn.size(), 2u);
  EXPECT_TRUE(breaks_every_cycle(g, all(6), torn));
}

// Larger than kExactTearingPorts: the greedy path. Random strongly connected
// graphs (a Hamiltonian ring plus chords) must come out acyclic and minimal: no
// chosen port can be given back.
TEST(Tearing, GreedyOnLargeComponentsBreaksEveryCycleMinimally) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 20 + trial;
    ASSERT_GT(n, kExactTearingPorts);
    Graph g(n);
    for (int v = 0; v < n; ++v) g[v].push_back((v + 1) % n);
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int c = 0; c < n / 2; ++c) g[pick(rng)].push_back(pick(rng));
    auto torn = choose_tearing(g, all(n), ones(n));
    ASSERT_FALSE(torn.empty());
    EXPECT_TRUE(breaks_every_cycle(g, all(n), torn)) << "trial " << trial;
    for (size_t i = 0; i < torn.size(); ++i) {
      std::vector<int> fewer = torn;
      fewer.erase(fewer.begin() + static_cast<long>(i));
      EXPECT_FALSE(breaks_every_cycle(g, all(n), fewer)) << "port " << torn[i] << " is not needed";
    }
  }
}

TEST(Tearing, GreedyFindsTheHubOfAStar) {
  // 30 two-cycles all through port 0: one port suffices, and greedy sees it.
  const int n = 31;
  Graph g(n);
  for (int v = 1; v < n; ++v) {
    g[0].push_back(v);
    g[v].push_back(0);
  }
  EXPECT_THAT(choose_tearing(g, all(n), ones(n)), ElementsAre(0));
}

TEST(Tearing, ExactAgreesWithBruteForceOnSmallRandomComponents) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 3 + trial % 8;
    Graph g(n);
    for (int v = 0; v < n; ++v) g[v].push_back((v + 1) % n);
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int c = 0; c < n; ++c) g[pick(rng)].push_back(pick(rng));
    auto torn = choose_tearing(g, all(n), ones(n));
    EXPECT_TRUE(breaks_every_cycle(g, all(n), torn));
    // No smaller set works.
    size_t smallest = static_cast<size_t>(n);
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      std::vector<int> s;
      for (int v = 0; v < n; ++v)
        if ((mask >> v) & 1u) s.push_back(v);
      if (s.size() < smallest && breaks_every_cycle(g, all(n), s)) smallest = s.size();
    }
    EXPECT_EQ(torn.size(), smallest) << "trial " << trial;
  }
}

}  // namespace
}  // namespace blocksim
