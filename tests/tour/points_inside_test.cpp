// Points that rounding left outside their targets are moved inside, the tour re-measured; points
// inside stay as they are.
#include "tour/points_inside.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace tspcn::tour {
namespace {

TEST(PointsInside, MovesARoundedPointInsideFarFromTheOrigin) {
  const double far = 1e15;  // a double's spacing here is 0.125
  const Instance inst(
      {testing::disk({far, far, 0.0}, 2.0), testing::disk({far + 40.0, far, 0.0}, 2.0),
       testing::disk({far, far + 40.0, 0.0}, 2.0)},
      2, "far");
  Tour tour;
  tour.order = {0, 1, 2};
  // The first point one spacing (0.125) beyond the boundary (what rounding an optimum does), the
  // others inside.
  tour.points = {{far - 2.125, far, 0.0}, {far + 39.0, far, 0.0}, {far, far + 39.0, 0.0}};
  ASSERT_FALSE(inst[0].shape().contains(tour.points[0]));
  tour.length = closed_length(tour.points);
  const std::vector<Point> before = tour.points;
  EXPECT_EQ(move_points_inside(inst, tour), 1);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(inst[k].shape().contains(tour.points[k])) << k;
  EXPECT_EQ(tour.points[1], before[1]);
  EXPECT_EQ(tour.points[2], before[2]);
  EXPECT_LT(distance(tour.points[0], before[0]), 0.5);  // a small step towards the centre
  EXPECT_DOUBLE_EQ(tour.length, closed_length(tour.points));
  EXPECT_EQ(move_points_inside(inst, tour), 0);  // nothing left to move
}

}  // namespace
}  // namespace tspcn::tour
