// The skeleton search: corners only, covering tours, never longer than where it started.
#include "heuristic/skeleton_search.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <tuple>

#include "exact/coverage.hpp"
#include "test_support.hpp"

namespace tspcn::heuristic {
namespace {

// Heavily overlapping random disks (radius 2 to 4 in a 20 x 20 square), no depot.
Instance overlapping_instance(int n, unsigned seed) {
  return tspcn::testing::random_disks(n, seed, 20.0, 2.0, 4.0, "overlapping");
}

// An overlapping instance and the ids of all its targets.
struct Case {
  Case(int n, unsigned seed) : inst(overlapping_instance(n, seed)), ids(inst.size()) {
    std::iota(ids.begin(), ids.end(), 0);
  }
  Instance inst;
  std::vector<int> ids;
};

double tour_length(const std::vector<Point>& p) {
  double sum = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) sum += distance(p[k], p[(k + 1) % p.size()]);
  return sum;
}

void expect_covering(const Instance& inst, const std::vector<int>& ids, const Skeleton& s) {
  ASSERT_GE(s.order.size(), 3u);
  ASSERT_EQ(s.order.size(), s.points.size());
  for (std::size_t k = 0; k < s.order.size(); ++k)
    EXPECT_LE(inst[s.order[k]].distance_to(s.points[k]), 1e-9);
  for (int id : ids)
    EXPECT_LE(exact::distance_to_tour(inst, inst[id], s.order, s.points), 1e-7) << id;
  EXPECT_NEAR(tour_length(s.points), s.length, 1e-9 * s.length);
}

TEST(IsCorner, WhereTheTourTurns) {
  const Target disk = tspcn::testing::disk({0, 0, 0}, 1.0);
  EXPECT_TRUE(is_corner(disk, {-5, 5}, {0, 1}, {5, 5}));    // turns on the boundary
  EXPECT_FALSE(is_corner(disk, {-5, 1}, {0, 1}, {5, 1}));   // straight through
  EXPECT_FALSE(is_corner(disk, {-5, 5}, {-5, 5}, {5, 5}));  // a zero-length leg
  EXPECT_TRUE(
      is_corner(tspcn::testing::disk({0, 0, 0}, 0.0), {-5, 5}, {0, 0}, {0, 0}));  // a point target
}

TEST(SkeletonSearch, CornersOfAStraightRunDropThePassengers) {
  // Four unit disks on the x axis visited out and back: the middle ones lie on straight legs.
  const Instance inst(
      {tspcn::testing::disk({0, 0, 0}, 0.0), tspcn::testing::disk({10, 0, 0}, 1.0),
       tspcn::testing::disk({20, 0, 0}, 1.0), tspcn::testing::disk({30, 5, 0}, 0.0)},
      2, "line");
  std::vector<int> ids(4);
  std::iota(ids.begin(), ids.end(), 0);
  FixedOrderOptimizer optimizer(inst);
  SkeletonSearch search(inst, ids, optimizer, 1e-12);
  const Skeleton tour{{0, 1, 2, 3}, {{0, 0}, {10, 0.5}, {20, 1.0}, {30, 5}}, 0.0};
  const Skeleton corners = search.corners_of(tour);
  // (10, 0.5) lies inside its disk: not a corner; (20, 1) is on its boundary where the tour turns.
  EXPECT_EQ(corners.order, (std::vector<int>{0, 2, 3}));
}

TEST(SkeletonSearch, CoverTouchesEveryTarget) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Case c(40, seed);
    const auto& [inst, ids] = std::tie(c.inst, c.ids);
    FixedOrderOptimizer optimizer(inst);
    SkeletonSearch search(inst, ids, optimizer, 1e-12);
    // Three targets only: covering must add every target their triangle misses.
    Skeleton start{{0, 1, 2}, {}, 0.0};
    for (int id : start.order) start.points.push_back(tspcn::testing::center(inst[id]));
    const Skeleton covered = search.cover(start);
    SCOPED_TRACE(seed);
    expect_covering(inst, ids, covered);
  }
}

TEST(SkeletonSearch, ImproveNeverLengthensAndStaysCovering) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Case c(60, seed);
    const auto& [inst, ids] = std::tie(c.inst, c.ids);
    FixedOrderOptimizer optimizer(inst);
    SkeletonSearch search(inst, ids, optimizer, 1e-12);
    // Every target in index order: a poor but covering tour.
    const OrderOptimum full = optimizer.solve(ids);
    const Skeleton start{ids, full.points, full.length};
    std::mt19937_64 rng(seed);
    const Skeleton best = search.improve(start, 30, rng);
    SCOPED_TRACE(seed);
    EXPECT_LE(best.length, start.length);
    EXPECT_LT(best.length, 0.9 * start.length);  // index order is far from good
    expect_covering(inst, ids, best);
    // Same seed, same result.
    std::mt19937_64 again(seed);
    EXPECT_EQ(search.improve(start, 30, again).order, best.order);
  }
}

TEST(SkeletonSearch, CornersOfAnOptimalTourStillTouchEveryTarget) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Case c(40, seed);
    const auto& [inst, ids] = std::tie(c.inst, c.ids);
    FixedOrderOptimizer optimizer(inst);
    SkeletonSearch search(inst, ids, optimizer, 1e-12);
    const OrderOptimum full = optimizer.solve(ids);
    const Skeleton corners = search.corners_of({ids, full.points, full.length});
    SCOPED_TRACE(seed);
    EXPECT_LT(corners.order.size(), ids.size());
    expect_covering(inst, ids, corners);
  }
}

}  // namespace
}  // namespace tspcn::heuristic
