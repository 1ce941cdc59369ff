#include "geometry/point_between.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace tspcn::geometry {
namespace {

TEST(BestPointBetween, SegmentCrossingTheDiskCostsNothing) {
  const Detour d = best_point_between(tspcn::testing::disk({5, 0.5, 0}, 1), {0, 0, 0}, {10, 0, 0});
  EXPECT_EQ(d.cost, 0.0);
  EXPECT_LE(distance(d.point, {5, 0.5, 0}), 1.0);
}

TEST(BestPointBetween, SymmetricCase) {
  // a and b symmetric about the disk's axis: the optimum is the disk's nearest point on the axis.
  const Detour d = best_point_between(tspcn::testing::disk({0, 5, 0}, 1), {-3, 0, 0}, {3, 0, 0});
  EXPECT_NEAR(d.point.x, 0.0, 1e-12);
  EXPECT_NEAR(d.point.y, 4.0, 1e-12);
  EXPECT_NEAR(d.cost, 2 * 5.0 - 6.0, 1e-12);
}

TEST(BestPointBetween, MatchesDenseSamplingOfTheCircle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-10, 10), R(0.1, 4);
  for (int trial = 0; trial < 300; ++trial) {
    const Target t = tspcn::testing::disk({U(rng), U(rng), 0, R(rng)});
    const Point a{U(rng), U(rng), 0}, b{U(rng), U(rng), 0};
    const Detour d = best_point_between(t, a, b);
    EXPECT_LE(distance(d.point, tspcn::testing::center(t)),
              tspcn::testing::radius(t) * (1 + 1e-12));
    double best = 1e300;
    for (int s = 0; s < 20000; ++s) {
      const double th = 2 * M_PI * s / 20000;
      const Point p{tspcn::testing::center(t).x + tspcn::testing::radius(t) * std::cos(th),
                    tspcn::testing::center(t).y + tspcn::testing::radius(t) * std::sin(th), 0};
      best = std::min(best, distance(a, p) + distance(p, b));
    }
    if (d.cost > 0) {
      EXPECT_LE(distance(a, d.point) + distance(d.point, b), best + 1e-9);
    }
  }
}

TEST(BestPointBetween, StaysInTheDiskBetweenNearlyEqualPoints) {
  // b - c nearly parallel to a - c: the frame's second axis came out of a cancelling subtraction
  // and the point left the disk by up to 2e-8 of its radius, a detour shorter than possible.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-10, 10), R(0.01, 4);
  for (int trial = 0; trial < 2000; ++trial) {
    const Target t = tspcn::testing::disk({U(rng), U(rng), 0, R(rng)});
    const Point a{U(rng), U(rng), 0}, b = a + Point{1e-9, -2e-9, 0};
    const Detour d = best_point_between(t, a, b);
    EXPECT_LE(distance(d.point, tspcn::testing::center(t)), tspcn::testing::radius(t) * (1 + 1e-13))
        << "trial " << trial;
    EXPECT_LE(t.shape().detour_at_least(a, b), d.cost) << "trial " << trial;
  }
}

TEST(BestPointBetween, WorksInSpace) {
  const Detour d = best_point_between(tspcn::testing::disk({0, 0, 5}, 1), {-3, 0, 0}, {3, 0, 0});
  EXPECT_NEAR(d.point.z, 4.0, 1e-12);
  EXPECT_NEAR(d.cost, 4.0, 1e-12);
}

TEST(DetourAtLeast, IsTightWhereTheBestPointFacesTheSegmentsMiddle) {
  const Target t = tspcn::testing::disk({0, 5, 0}, 1);
  EXPECT_NEAR(t.shape().detour_at_least({-3, 0, 0}, {3, 0, 0}), 4.0, 1e-9);  // the detour is 4
  EXPECT_NEAR(t.shape().detour_at_least({0, 0, 0}, {0, 0, 0}), 8.0, 1e-9);   // there and back
  EXPECT_EQ(t.shape().detour_at_least({-3, 4.5, 0}, {3, 4.5, 0}), 0.0);      // the leg crosses
}

TEST(DetourAtLeast, NeverExceedsTheDetourOfDisksAndBalls) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-10, 10), R(0.01, 4), Z(-3, 3);
  int positive = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const bool ball = trial % 2 == 1;
    const Target t = tspcn::testing::disk({U(rng), U(rng), ball ? Z(rng) : 0.0, R(rng)});
    const Point a{U(rng), U(rng), ball ? Z(rng) : 0.0};
    // Every fourth leg is short, where the bound is nearly exact.
    const Point b =
        trial % 4 == 0 ? a + Point{1e-3, -2e-3, 0} : Point{U(rng), U(rng), ball ? Z(rng) : 0.0};
    const double bound = t.shape().detour_at_least(a, b);
    const Detour d = best_point_between(t, a, b);
    EXPECT_LE(bound, d.cost) << "trial " << trial;
    if (bound > 0.0) ++positive;
  }
  EXPECT_GT(positive, 1000);  // the bound rules something out
}

}  // namespace
}  // namespace tspcn::geometry
