// The certified lower bound of an order (internal form working on arrays).
#pragma once

#include <span>

#include "tspcn/shape.hpp"

namespace tspcn::tour {

/// -sum_i h_i(w_i - w_{i-1}) minus a bound on its rounding error, h_i the support function of
/// shape i taken about `origin`: at most the length of every closed tour visiting the shapes in
/// this order (w_i, the direction of the leg leaving position i, scaled into the unit ball if
/// needed; a zero w_i stands for a leg that is not there, as in an open chain). Any origin gives
/// a valid bound (the sum is translation invariant); one near the shapes keeps the rounding
/// error small.
double certified_bound(std::span<const Shape* const> shapes, std::span<const Point> directions,
                       Point origin);

}  // namespace tspcn::tour
