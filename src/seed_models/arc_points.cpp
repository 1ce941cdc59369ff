#include "seed_models/arc_points.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seed_models/circle.hpp"

namespace tspcn::seed_models {

std::vector<Point> arc_midpoints(const Target& t, int arcs) {
  const Circle target = circle(t);
  if (target.radius == 0.0) return {target.center};
  std::vector<Point> points;
  for (int a = 0; a < arcs; ++a) {
    const double angle = 2.0 * std::numbers::pi * (a + 0.5) / arcs;
    points.push_back(target.center +
                     Point{target.radius * std::cos(angle), target.radius * std::sin(angle), 0.0});
  }
  return points;
}

SectorBox sector_box(double radius, int arcs, int arc) {
  const double from = 2.0 * std::numbers::pi * arc / arcs;
  const double to = 2.0 * std::numbers::pi * (arc + 1) / arcs;
  // The slice holds the center, both arc ends and the arc's extreme points on the axes.
  SectorBox box{0.0, 0.0, 0.0, 0.0};
  auto include = [&](double angle) {
    const double x = radius * std::cos(angle), y = radius * std::sin(angle);
    box.x_min = std::min(box.x_min, x);
    box.x_max = std::max(box.x_max, x);
    box.y_min = std::min(box.y_min, y);
    box.y_max = std::max(box.y_max, y);
  };
  include(from);
  include(to);
  for (int q = 0; q <= 4; ++q) {
    const double axis = q * std::numbers::pi / 2.0;
    if (axis > from && axis < to) include(axis);
  }
  return box;
}

}  // namespace tspcn::seed_models
