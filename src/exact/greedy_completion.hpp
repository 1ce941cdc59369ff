// Turning a partial tour into a tour through every target (internal): for the branch and bound's
// complete nodes, and as its primal heuristic on open nodes.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::exact {

/// Inserts every target of `ids` missing from `order` that the tour touches (within
/// `tolerance`) on the leg nearest to it, at its point closest to that leg, in the order of those
/// points along the leg. Targets the tour does not touch are inserted too, on their nearest leg.
void insert_on_nearest_legs(const Instance& instance, const std::vector<int>& ids,
                            std::vector<int>& order, std::vector<Point>& points);

/// Cheapest insertion: the targets of `ids` missing from `order` and farther than `tolerance` from
/// the tour, farthest first, each where its detour is smallest (points fixed), skipping those an
/// earlier insertion made touched; then insert_on_nearest_legs for the rest.
void complete_greedily(const Instance& instance, const std::vector<int>& ids,
                       std::vector<int>& order, std::vector<Point>& points, double tolerance);

}  // namespace tspcn::exact
