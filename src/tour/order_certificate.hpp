// The certified lower bound of an order (internal form working on arrays).
#pragma once

#include <span>

#include "tspcn/geometry.hpp"

namespace tspcn::tour {

/// sum_i [ (c_i - origin) . (w_{i-1} - w_i) - r_i |w_{i-1} - w_i| ] minus a bound on its
/// rounding error: at most the length of every closed tour visiting the disks in this order.
/// Any origin gives a valid bound (the sum is translation invariant); one near the centers keeps
/// the rounding error small.
double certified_bound(std::span<const Point> centers, std::span<const double> radii,
                       std::span<const Point> directions, Point origin);

}  // namespace tspcn::tour
