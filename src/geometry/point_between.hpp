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

/// A lower bound on min |a - p| + |p - b| - |a - b| over the ball of radius r around c (and so
/// over any set inside it). Every point p at distance h from the segment ab has |a - p| +
/// |p - b| >= sqrt(L^2 + 4 h^2), L = |a - b| (least where p faces the segment's middle); with d
/// the segment's distance to the ball, the detour is at least sqrt(L^2 + 4 d^2) - L =
/// 4 d^2 / (sqrt(L^2 + 4 d^2) + L), here lowered by 1e-12 of the lengths, more than the rounding
/// of an exact detour's cost. 0 when the segment meets the ball.
double detour_past_ball(Point a, Point b, Point c, double r);

}  // namespace tspcn::geometry
