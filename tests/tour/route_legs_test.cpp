// The cheap lower bound on a target's distance to a leg, against the shapes' exact distance.
#include "tour/route_legs.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tspcn/shapes.hpp"

namespace tspcn::tour {
namespace {

// Random legs around `shape`, some crossing it: the bound is never negative nor above the exact
// distance, and it is positive often enough to rule legs out.
void expect_lower_bound(const Shape& shape, bool planar, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  auto random_point = [&] {
    return Point{coordinate(rng), coordinate(rng), planar ? 0.0 : coordinate(rng)};
  };
  const Box bounds = shape.bounds();
  int positive = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Point a = random_point(), b = random_point();
    const double exact = shape.distance_to_segment(a, b);
    const double bound = distance_to_leg_at_least(bounds, a, b);
    EXPECT_LE(bound, exact + 1e-12) << shape.type() << " trial " << trial;
    EXPECT_GE(bound, 0.0);
    positive += bound > 0.0;
  }
  EXPECT_GT(positive, 100) << shape.type() << ": the bound should rule out far legs";
}

TEST(RouteLegs, TheBoxBoundIsBelowTheDistanceToEveryShape) {
  std::mt19937_64 rng(7);
  expect_lower_bound(*shapes::disk({1.0, -2.0, 0.0}, 1.5), true, rng);
  expect_lower_bound(*shapes::ball({1.0, -2.0, 3.0}, 2.0), false, rng);
  expect_lower_bound(*shapes::point({2.0, 3.0, 0.0}), true, rng);
  expect_lower_bound(*shapes::polygon({{0, 0, 0}, {3, 0, 0}, {4, 2, 0}, {1, 3, 0}}), true, rng);
  expect_lower_bound(*shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 30.0, 4.0), false, rng);
}

TEST(RouteLegs, TheBoxBoundOfAPointAndAnAxisParallelLegIsTheDistance) {
  const Box p{{5.0, 1.0, 0.0}, {5.0, 1.0, 0.0}};
  EXPECT_DOUBLE_EQ(distance_to_leg_at_least(p, {0.0, 4.0, 0.0}, {10.0, 4.0, 0.0}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_leg_at_least(p, {8.0, 1.0, 0.0}, {9.0, 1.0, 0.0}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_leg_at_least(p, {8.0, 5.0, 0.0}, {9.0, 5.0, 0.0}), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_leg_at_least(p, {0.0, 0.0, 0.0}, {10.0, 2.0, 0.0}), 0.0);
}

}  // namespace
}  // namespace tspcn::tour
