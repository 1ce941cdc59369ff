// Local search on a plan with its points held: between routes relocate (a target to another
// route's leg), exchange (two targets of two routes trade places) and 2-opt* (two routes trade
// their ends); within a route a shift (a target to another leg) and 2-opt; tried near each
// target's neighbours, each taken when its estimate improves the
// plan's score; the fixed-order optimizer then re-optimises the changed routes' points (which
// only shortens them).
#pragma once

#include <random>

#include "fleet/plan.hpp"
#include "fleet/plan_legs.hpp"
#include "fleet/route_optimizer.hpp"
#include "heuristic/neighbor_lists.hpp"

namespace tspcn::fleet {

struct DescentStatistics {
  long relocations = 0, exchanges = 0, tail_swaps = 0, shifts = 0, two_opts = 0;
};

/// Improves the plan until no move helps (or the clock runs out). Returns the moves made.
DescentStatistics inter_route_descent(Plan& plan, const Objective& objective, const PlanLegs& legs,
                                      const heuristic::NeighborLists& neighbors,
                                      RouteOptimizer& optimizer, std::mt19937_64& rng,
                                      const heuristic::SearchClock& clock);

}  // namespace tspcn::fleet
