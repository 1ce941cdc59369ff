// The shared-edge crossover: the child is a cycle through the parents' targets that keeps every
// edge they share (an open route's locked edge among them), joins their paths by one new edge
// each, each join to the nearest free path end among the neighbours, and is the same for the same
// random draws.
#include "heuristic/shared_edge_crossover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <utility>

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/tour_state.hpp"
#include "test_support.hpp"

namespace tspcn::heuristic {
namespace {

Instance random_disks(int n, unsigned seed) {
  return tspcn::testing::random_disks(n, seed, 100.0, 0.5, 3.0);
}

TourState at_centres(const Instance& inst, const std::vector<int>& order, const Route& route = {}) {
  TourState tour(inst.size(), order, route);
  for (int id : order) tour.point(id) = inst[id].anchor();
  return tour;
}

using Edge = std::pair<int, int>;
std::set<Edge> edges(const std::vector<int>& order) {
  std::set<Edge> out;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int u = order[k], v = order[(k + 1) % order.size()];
    out.insert({std::min(u, v), std::max(u, v)});
  }
  return out;
}

// b: a with a few segments reversed and moved (the parents share most edges).
std::vector<int> related(std::vector<int> a, std::mt19937_64& rng, int changes) {
  const int n = static_cast<int>(a.size());
  for (int c = 0; c < changes; ++c) {
    int i = std::uniform_int_distribution<int>(1, n - 2)(rng);
    int j = std::uniform_int_distribution<int>(i + 1, n - 1)(rng);
    std::reverse(a.begin() + i, a.begin() + j);
  }
  return a;
}

TEST(SharedEdgeCrossover, SameCycleGivesNoChild) {
  const Instance inst = random_disks(30, 1);
  std::vector<int> order(30);
  std::iota(order.begin(), order.end(), 0);
  std::vector<int> reversed(order.rbegin(), order.rend());
  std::rotate(reversed.begin(), reversed.begin() + 7, reversed.end());
  const NeighborLists nb(inst, order, 10);
  std::mt19937_64 rng(3);
  EXPECT_TRUE(
      shared_edge_crossover(at_centres(inst, order), at_centres(inst, reversed), nb, rng).empty());
}

TEST(SharedEdgeCrossover, KeepsSharedEdgesAndJoinsNearestEnds) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const int n = 80;
    const Instance inst = random_disks(n, seed);
    std::vector<int> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    const NeighborLists nb(inst, ids, 10);
    std::mt19937_64 rng(seed);
    std::vector<int> a = ids;
    std::shuffle(a.begin(), a.end(), rng);
    const std::vector<int> b = related(a, rng, 6);
    const TourState ta = at_centres(inst, a), tb = at_centres(inst, b);
    std::mt19937_64 draw(seed), again(seed);
    const std::vector<int> child = shared_edge_crossover(ta, tb, nb, draw);
    EXPECT_EQ(child, shared_edge_crossover(ta, tb, nb, again));
    ASSERT_EQ(child.size(), a.size());
    std::vector<int> sorted = child;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, ids);
    const std::set<Edge> ea = edges(a), eb = edges(b), ec = edges(child);
    std::set<Edge> shared;
    std::set_intersection(ea.begin(), ea.end(), eb.begin(), eb.end(),
                          std::inserter(shared, shared.end()));
    for (const Edge& e : shared) EXPECT_TRUE(ec.count(e)) << "seed " << seed;
    // One join per path: as many new edges as `a` has edges that `b` lacks.
    int joins = 0;
    for (const Edge& e : ec) joins += shared.count(e) == 0;
    EXPECT_EQ(joins, static_cast<int>(ea.size() - shared.size())) << "seed " << seed;
    // Each join but the closing one leaves a path's end for the nearest end of a path not yet
    // in the child, when one is among its neighbours.
    std::set<int> placed;
    for (std::size_t k = 0; k + 1 < child.size(); ++k) {
      placed.insert(child[k]);
      const int u = child[k], v = child[k + 1];
      if (shared.count({std::min(u, v), std::max(u, v)})) continue;
      // The ends still free: targets not placed whose path has not begun; v's path starts here.
      double nearest = 1e300;
      for (int w : nb.of(u)) {
        if (placed.count(w)) continue;
        const int pw = static_cast<int>(std::find(child.begin(), child.end(), w) - child.begin());
        const bool end = pw == 0 || pw + 1 == static_cast<int>(child.size()) ||
                         !shared.count({std::min(w, child[pw - 1]), std::max(w, child[pw - 1])}) ||
                         !shared.count({std::min(w, child[pw + 1]), std::max(w, child[pw + 1])});
        if (end) nearest = std::min(nearest, distance(inst[u].anchor(), inst[w].anchor()));
      }
      if (nearest < 1e300)
        EXPECT_LE(distance(inst[u].anchor(), inst[v].anchor()), nearest + 1e-12) << "seed " << seed;
    }
  }
}

TEST(SharedEdgeCrossover, KeepsAnOpenRoutesLockedEdge) {
  const int n = 40;
  const Instance inst = random_disks(n, 7);
  const Route route = Route::path(0, 1, -1);  // both ends fixed: the locked edge 1-0
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  const NeighborLists nb(inst, ids, 10);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> a(ids.begin() + 2, ids.end());
    std::shuffle(a.begin(), a.end(), rng);
    a.insert(a.begin(), 0);
    a.push_back(1);  // ... 1, 0: the cycle holds the locked edge
    std::vector<int> b = related(a, rng, 4);
    const std::vector<int> child =
        shared_edge_crossover(at_centres(inst, a, route), at_centres(inst, b, route), nb, rng);
    if (child.empty()) continue;
    EXPECT_TRUE(edges(child).count({0, 1}));
    EXPECT_NO_THROW(TourState(inst.size(), child, route));
  }
}

}  // namespace
}  // namespace tspcn::heuristic
