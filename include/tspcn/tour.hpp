// A route: the visiting order of the targets and the point chosen in each; a closed tour, or an
// open path (the instance's route model, route.hpp).
#pragma once

#include <span>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn {

struct Tour {
  /// Target ids in visiting order; a closed tour closes back to order.front(). An open path runs
  /// from order.front() (its fixed start, when it has one) to order.back() (its fixed end, when
  /// it has one) and leaves the free-end node out.
  std::vector<int> order;
  /// points[k] is the point chosen for target order[k].
  std::vector<Point> points;
  /// Total length: of the closed polygon through points, or of the open polyline.
  double length = 0.0;
  /// An open path (no leg from the last point back to the first).
  bool open = false;
};

/// Length of the closed polygon through the points (0 for fewer than two points).
double closed_length(std::span<const Point> points);
/// Length of the open polyline through the points (no leg back to the first).
double path_length(std::span<const Point> points);

}  // namespace tspcn
