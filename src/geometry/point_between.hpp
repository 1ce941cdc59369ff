// Segments, and the best point of a target for a detour between two fixed points.
#pragma once

#include "tspcn/target.hpp"

namespace tspcn::geometry {

using tspcn::Detour;

/// Minimises |a - p| + |p - b| over p in the target (Shape::best_point_between).
inline Detour best_point_between(const Target& target, Point a, Point b) {
  return target.shape().best_point_between(a, b);
}

/// The point of the segment ab closest to q.
Point closest_on_segment(Point a, Point b, Point q);

}  // namespace tspcn::geometry
