// Cheapest insertion from the convex hull: a permutation of the ids, the hull order on convex
// points, a cheaper detour inserted first, and degenerate inputs.
#include "heuristic/cheapest_insertion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "heuristic/leg_insertion.hpp"
#include "test_support.hpp"

namespace tspcn::heuristic {
namespace {

Instance make(const std::vector<Target>& targets) {
  return Instance(targets, 2, "test");
}

std::vector<int> order_of(const Instance& inst, const std::vector<int>& ids) {
  return cheapest_insertion_order(inst, ids, NeighborLists(inst, ids, 10));
}

std::vector<int> all_ids(const Instance& inst) {
  std::vector<int> ids(inst.size());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

// The order as a cycle starting at its smallest id, oriented towards the smaller neighbour.
std::vector<int> canonical(std::vector<int> order) {
  std::rotate(order.begin(), std::min_element(order.begin(), order.end()), order.end());
  if (order.size() > 2 && order.back() < order[1]) std::reverse(order.begin() + 1, order.end());
  return order;
}

TEST(CheapestInsertion, GivesEveryIdOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 50.0), radius(0.0, 4.0);
  std::vector<Target> t;
  for (int i = 0; i < 200; ++i)
    t.push_back(tspcn::testing::disk({coord(rng), coord(rng), 0.0, radius(rng)}));
  const Instance inst = make(t);
  std::vector<int> ids;  // a subset, as the search passes when dominated targets are left out
  for (int i = 0; i < 200; i += 3) ids.push_back(i);
  std::vector<int> order = order_of(inst, ids);
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, ids);
}

TEST(CheapestInsertion, PointsInConvexPositionKeepTheHullOrder) {
  // Twelve points on a circle, listed in a scrambled order: the hull is the optimal tour.
  const std::vector<int> slot = {5, 0, 9, 3, 11, 7, 1, 10, 2, 8, 4, 6};
  std::vector<Target> t;
  for (int s : slot) {
    const double a = 2 * std::numbers::pi * s / 12;
    t.push_back(tspcn::testing::disk({10 * std::cos(a), 10 * std::sin(a), 0.0}, 0.0));
  }
  const Instance inst = make(t);
  std::vector<int> expected(12);
  for (int s = 0; s < 12; ++s)
    expected[s] = static_cast<int>(std::find(slot.begin(), slot.end(), s) - slot.begin());
  EXPECT_EQ(canonical(order_of(inst, all_ids(inst))), canonical(expected));
}

TEST(CheapestInsertion, InsertsEachInteriorPointOnItsNearestHullLeg) {
  // A square with one point just inside each side: each goes between that side's corners.
  const Instance inst =
      make({tspcn::testing::disk({0, 0, 0}, 0.0), tspcn::testing::disk({10, 0, 0}, 0.0),
            tspcn::testing::disk({10, 10, 0}, 0.0), tspcn::testing::disk({0, 10, 0}, 0.0),
            tspcn::testing::disk({5, 1, 0}, 0.0), tspcn::testing::disk({9, 5, 0}, 0.0),
            tspcn::testing::disk({5, 9, 0}, 0.0), tspcn::testing::disk({1, 5, 0}, 0.0)});
  EXPECT_EQ(canonical(order_of(inst, all_ids(inst))), (std::vector<int>{0, 4, 1, 5, 2, 6, 3, 7}));
}

TEST(CheapestInsertion, HandlesCollinearAndCoincidentCentres) {
  std::vector<Target> line, same;
  for (int i = 0; i < 9; ++i) {
    line.push_back(
        tspcn::testing::disk({static_cast<double>((i * 5) % 9), 2.0 * ((i * 5) % 9), 0.0}, 0.5));
    same.push_back(tspcn::testing::disk({3.0, 4.0, 0.0}, 1.0 + i));
  }
  for (const Instance& inst : {make(line), make(same)}) {
    std::vector<int> order = order_of(inst, all_ids(inst));
    std::sort(order.begin(), order.end());
    EXPECT_EQ(order, all_ids(inst));
  }
}

// A ruin that takes every target out of an open route leaves its two own nodes, joined both ways
// by the locked pair; a target put back goes between them (before, no leg passed and the
// insertion read before its array: found by tests/stress/run under ThreadSanitizer).
TEST(LegInsertion, ATargetGoesBetweenTheRouteOwnNodesAlone) {
  for (const bool with_end : {true, false}) {
    std::vector<Target> targets{Target::start({0, 0, 0}), Target::disk({5, 5, 0}, 1.0)};
    if (with_end) targets.push_back(Target::end({10, 0, 0}));
    const Instance inst(targets, 2, "ends", true);
    const Route& route = inst.route();
    const int other = with_end ? route.end() : route.free_node();
    TourState tour(inst.size(), {route.start(), other}, route);
    for (int id : {route.start(), other}) tour.point(id) = inst[id].anchor();
    insert_cheapest(inst, NeighborLists(inst, {1}, 10), tour, 1);
    ASSERT_EQ(tour.size(), 3);
    ASSERT_TRUE(tour.contains(1));
    EXPECT_LE(inst[1].distance_to(tour.point(1)), 1e-9);
    // The path from the start through the disk (to the end): at most through its centre.
    const double through =
        distance({0, 0, 0}, tour.point(1)) + (with_end ? distance(tour.point(1), {10, 0, 0}) : 0.0);
    EXPECT_LE(through, with_end ? 2 * std::sqrt(50.0) : std::sqrt(50.0) - 1.0 + 1e-9);
  }
}

}  // namespace
}  // namespace tspcn::heuristic
