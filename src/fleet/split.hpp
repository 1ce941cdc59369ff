// A first plan from one route through every target (Prins' split): the route's stops, in its
// order and at its points, cut into at most K consecutive pieces, each a vehicle's route, so
// that the plan scores best (the longest piece least for "max"; the least total within the route
// limit for "sum"; the least violation when no cut meets the limit). With timing each piece's
// lateness (schedule.hpp) is part of its violation.
#pragma once

#include "fleet/plan.hpp"
#include "fleet/route_ends.hpp"
#include "fleet/schedule.hpp"

namespace tspcn::fleet {

/// `stops` and `points`: the single route's stops in visiting order and their points. The plan
/// has objective.vehicles() routes (the unused ones empty); O(K n^2).
Plan split_route(const std::vector<int>& stops, const std::vector<Point>& points,
                 const RouteEnds& ends, const Objective& objective, const Schedule& schedule);

}  // namespace tspcn::fleet
