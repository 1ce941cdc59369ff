// A local search on the visiting order for model T1 (internal): each order is priced with its
// best candidate points (dynamic programming over the cycle), and 2-opt and Or-opt moves are made
// while one shortens the T1 tour. It gives branch and cut a start tour whose length is the cutoff;
// the default heuristic's order is good for the circles, not for their arc midpoints (random40_s1:
// 402.16 for that order's points, 388.04 found by CBC).
#pragma once

#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn::seed_models {

/// The length of the shortest closed tour through one candidate point of each target, visiting
/// them in `order` (`points[target]`: its candidates).
double t1_order_length(const std::vector<std::vector<Point>>& points,
                       const std::vector<int>& order);

/// 2-opt and Or-opt (one to three targets moved, either way round) until no move shortens the T1
/// tour or `seconds` have passed (<= 0: no limit). Deterministic for a given order.
std::vector<int> improve_t1_order(const std::vector<std::vector<Point>>& points,
                                  std::vector<int> order, double seconds);

}  // namespace tspcn::seed_models
