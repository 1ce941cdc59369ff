// The certified lower bound of an order (internal form working on arrays).
#pragma once

#include <span>
#include <vector>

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

/// Where the gap between the closed tour through `points` and that bound lies: gap[i] =
/// (|d_i| - w_i . d_i) + (h_i(v_i) - v_i . p_i), for the leg d_i leaving position i and
/// v_i = w_i - w_{i-1}, both terms >= 0 (up to rounding); their sum is the gap. Zero at an optimum
/// with its directions; large where a point or a leg does not fit its neighbours' directions.
void gap_by_position(std::span<const Shape* const> shapes, std::span<const Point> directions,
                     std::span<const Point> points, std::vector<double>& gap);

}  // namespace tspcn::tour
