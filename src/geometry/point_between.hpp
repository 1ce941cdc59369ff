// The best point of a target for a detour between two fixed points.
#pragma once

#include "tspcn/geometry.hpp"

namespace tspcn::geometry {

struct Detour {
  Point point;  ///< the point of the target minimising |a - p| + |p - b|
  double cost;  ///< |a - p| + |p - b| - |a - b| (>= 0; 0 when segment ab meets the target)
};

/// Minimises |a - p| + |p - b| over p in the target (disk or ball). Exact to ~1e-12 relative.
Detour best_point_between(const Target& target, Point a, Point b);

/// The point of the segment ab closest to q.
Point closest_on_segment(Point a, Point b, Point q);

}  // namespace tspcn::geometry
