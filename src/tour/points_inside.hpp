// The last step of every method: the points written are inside their targets in floating point.
// Far from the origin a double's spacing can exceed a small target's size (at 1e15 it is 0.125, and
// an optimum on the boundary of a disk of radius 2 rounds to a point 0.05 outside it).
#pragma once

#include "tspcn/instance.hpp"
#include "tspcn/tour.hpp"

namespace tspcn::tour {

/// Moves every point of `tour` that lies outside its target (distance > 0 as computed) towards the
/// target's anchor, to the first of the points anchor + s (p - anchor), s = 1 - 2^-k, k = 40 .. 1,
/// then s = 0, that is inside; recomputes the length. Returns how many points moved.
int move_points_inside(const Instance& instance, Tour& tour);

}  // namespace tspcn::tour
