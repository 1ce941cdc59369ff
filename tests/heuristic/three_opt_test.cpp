// Sequential 3-opt by segment insertion: each move it applies shortens the tour (points fixed) by
// what it reckoned, keeps a valid cycle and the open route's locked edge, and it finds the long
// segment moves that Or-opt cannot make.
#include "heuristic/three_opt.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/or_opt.hpp"
#include "heuristic/tour_state.hpp"
#include "heuristic/two_opt.hpp"
#include "test_support.hpp"

namespace tspcn::heuristic {
namespace {

// Point targets (radius 0) at random in a 100 x 100 square.
Instance random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  std::vector<Target> t;
  for (int i = 0; i < n; ++i) t.push_back(tspcn::testing::disk({coord(rng), coord(rng), 0.0, 0.0}));
  return Instance(t, 2, "points");
}

TourState tour_at_centres(const Instance& inst, std::vector<int> order, const Route& route = {}) {
  TourState tour(inst.size(), order, route);
  for (int id : order) tour.point(id) = inst[id].anchor();
  return tour;
}

void expect_cycle(const TourState& t, int n) {
  std::vector<int> seen(n, 0);
  for (int k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t.position(t.at(k)), k);
    ++seen[t.at(k)];
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

// Runs the operator from every target until none improves; checks every move on the way.
long descend(ThreeOpt& op, TourState& tour, int n, double min_gain) {
  long moves = 0;
  for (bool improved = true; improved;) {
    improved = false;
    for (int id = 0; id < n; ++id) {
      const double before = tour.length();
      std::vector<int> touched;
      if (!op.improve(tour, id, touched)) continue;
      ++moves, improved = true;
      expect_cycle(tour, n);
      EXPECT_LT(tour.length(), before - min_gain);
      EXPECT_EQ(touched.size(), 6u);
    }
  }
  return moves;
}

TEST(ThreeOpt, EveryMoveShortensTheTourAndKeepsACycle) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const int n = 60;
    const Instance inst = random_points(n, seed);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);  // a random tour: the points are random
    TourState tour = tour_at_centres(inst, order);
    const std::vector<int> ids = order;
    const NeighborLists lists(inst, ids, 10);
    ThreeOpt op(MoveContext{inst, lists, 1e-9});
    const double start = tour.length();
    EXPECT_GT(descend(op, tour, n, 1e-9), 0) << seed;
    EXPECT_LT(tour.length(), 0.7 * start) << seed;
  }
}

TEST(ThreeOpt, ImprovesToursThatTwoOptAndOrOptLeave) {
  int improved = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const int n = 80;
    const Instance inst = random_points(n, 100 + seed);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    TourState tour = tour_at_centres(inst, order);
    const NeighborLists lists(inst, order, 10);
    const MoveContext context{inst, lists, 1e-9};
    TwoOpt two(context);
    OrOpt or_opt(context);
    for (bool moved = true; moved;) {  // a 2-opt + Or-opt local optimum
      moved = false;
      for (int id = 0; id < n; ++id) {
        std::vector<int> touched;
        moved |= two.improve(tour, id, touched) || or_opt.improve(tour, id, touched);
      }
    }
    ThreeOpt three(context);
    const double before = tour.length();
    if (descend(three, tour, n, 1e-9) > 0) ++improved;
    EXPECT_LE(tour.length(), before);
  }
  EXPECT_GE(improved, 2);  // 3 of these 10 local optima still hold a segment insertion
}

TEST(ThreeOpt, MovesALongSegmentInOneMove) {
  // 20 points on a circle visited in circular order but for the four 8..11 between 2 and 3:
  // one segment insertion (Or-opt moves at most three) puts them back.
  const double pi = std::acos(-1.0);
  std::vector<Target> t;
  for (int i = 0; i < 20; ++i)
    t.push_back(tspcn::testing::disk(
        {10.0 * std::cos(2 * pi * i / 20), 10.0 * std::sin(2 * pi * i / 20), 0.0, 0.0}));
  const Instance inst(t, 2, "circle");
  std::vector<int> all(20), order = {0, 1, 2, 8, 9, 10, 11, 3, 4, 5, 6, 7};
  std::iota(all.begin(), all.end(), 0);
  for (int i = 12; i < 20; ++i) order.push_back(i);
  TourState tour = tour_at_centres(inst, order);
  const NeighborLists lists(inst, all, 4);
  ThreeOpt op(MoveContext{inst, lists, 1e-9});
  EXPECT_EQ(descend(op, tour, 20, 1e-9), 1);
  EXPECT_NEAR(tour.length(), 20 * 2 * 10.0 * std::sin(pi / 20), 1e-9);  // the polygon
}

TEST(ThreeOpt, NeverRemovesTheLockedEdge) {
  const int n = 40;
  const Instance inst = random_points(n, 7);
  const Route route = Route::path(0, 1, -1);  // both ends fixed: the locked edge 1-0
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin() + 2, order.end(), std::mt19937(3));
  std::swap(order[1], order[n - 1]);  // ... 1 | 0 ...: 1 last, so 1-0 closes the cycle
  TourState tour = tour_at_centres(inst, order, route);
  ASSERT_TRUE(route.fits(tour.order()));
  const NeighborLists lists(inst, order, 10);
  ThreeOpt op(MoveContext{inst, lists, 1e-9});
  for (int id = 0; id < n; ++id) {
    std::vector<int> touched;
    op.improve(tour, id, touched);
    ASSERT_TRUE(tour.succ(0) == 1 || tour.pred(0) == 1);
  }
}

}  // namespace
}  // namespace tspcn::heuristic
