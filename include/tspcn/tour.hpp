// A closed tour: the visiting order of the targets and the point chosen in each.
#pragma once

#include <span>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn {

struct Tour {
  /// Target ids in visiting order; the tour closes back to order.front().
  std::vector<int> order;
  /// points[k] is the point chosen for target order[k].
  std::vector<Point> points;
  /// Total length of the closed polygon through points.
  double length = 0.0;
};

/// Length of the closed polygon through the points (0 for fewer than two points).
double closed_length(std::span<const Point> points);
/// Length of the open polyline through the points (no leg back to the first).
double path_length(std::span<const Point> points);

}  // namespace tspcn
