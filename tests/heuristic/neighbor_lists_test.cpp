// Candidate lists: the grid search gives each target its k nearest others by (gap, centre
// distance, id), in 2D and 3D, with equal and random radii; the lists read off a ranking are the
// same for any subset of the ranked targets.
#include "heuristic/neighbor_lists.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "test_support.hpp"

namespace tspcn::heuristic {
namespace {

std::vector<int> as_vector(std::span<const int> list) {
  return {list.begin(), list.end()};
}

Instance random_instance(int n, int dimension, bool random_radii, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0), radius(0.5, 12.0);
  std::vector<Target> targets;
  for (int i = 0; i < n; ++i) {
    const Point c{coordinate(rng), coordinate(rng), dimension == 3 ? coordinate(rng) : 0.0};
    const double r = random_radii ? radius(rng) : 2.0;
    targets.push_back(dimension == 3 ? testing::ball(c, r) : testing::disk(c, r));
  }
  return Instance(targets, dimension, "test");
}

// The k nearest of `ids` to `id` by brute force, in the lists' order.
std::vector<int> nearest(const Instance& inst, const std::vector<int>& ids, int id, int k) {
  std::vector<std::pair<std::pair<double, double>, int>> all;
  for (int j : ids)
    if (j != id)
      all.push_back(
          {{gap_between(inst[id], inst[j]), distance(inst[id].anchor(), inst[j].anchor())}, j});
  std::sort(all.begin(), all.end());
  std::vector<int> out;
  for (int i = 0; i < k && i < static_cast<int>(all.size()); ++i) out.push_back(all[i].second);
  return out;
}

TEST(NeighborLists, GridSearchFindsTheNearest) {
  for (const int dimension : {2, 3})
    for (const bool random_radii : {false, true}) {
      const Instance inst = random_instance(300, dimension, random_radii, 11 + dimension);
      std::vector<int> ids(inst.size());
      std::iota(ids.begin(), ids.end(), 0);
      const NeighborLists lists(inst, ids, 10);
      for (int id : ids)
        ASSERT_EQ(as_vector(lists.of(id)), nearest(inst, ids, id, 10))
            << "dimension " << dimension << ", random radii " << random_radii << ", target " << id;
    }
}

TEST(NeighborLists, RankingGivesTheSameListsOnSubsets) {
  std::mt19937 rng(5);
  for (const int dimension : {2, 3}) {
    const Instance inst = random_instance(200, dimension, true, 3 + dimension);
    std::vector<int> ids(inst.size());
    std::iota(ids.begin(), ids.end(), 0);
    const NeighborRanking ranking(inst, ids);
    for (const int size : {5, 40, 120, 200}) {
      std::vector<int> subset = ids;
      std::shuffle(subset.begin(), subset.end(), rng);
      subset.resize(size);
      const NeighborLists grid(inst, subset, 10), ranked(ranking, inst.size(), subset, 10);
      for (int id : subset)
        ASSERT_EQ(as_vector(ranked.of(id)), as_vector(grid.of(id))) << "subset " << size;
      // A target outside the subset has no list.
      for (int id : ids) {
        if (std::find(subset.begin(), subset.end(), id) == subset.end()) {
          EXPECT_TRUE(ranked.of(id).empty());
        }
      }
    }
  }
}

}  // namespace
}  // namespace tspcn::heuristic
