// The fleet search (the heuristic for several vehicles, a route-length limit, or time windows
// and a horizon: schedule.hpp): one route through every target (the single-route search,
// briefly), split into the best K consecutive pieces (split.hpp) for a first plan (with timing
// also the route reversed, and the targets in the order their windows close), then iterated
// local search on plans, on the fleet's threads (plan_search.hpp); the best plan is kept, and at
// the end each of its routes is polished by the single-route search on its own targets. A lower
// bound comes from the exact method on the single route (fleet_bounds.hpp).
#pragma once

#include <string>
#include <vector>

#include "fleet/plan.hpp"
#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::fleet {

struct FleetOutcome {
  Plan plan;
  Score score;
  double lower_bound = 0.0;  ///< certified, on the objective
  std::string stop_reason;
  /// Empty when the plan keeps the route limit, the windows and the horizon; else what it breaks
  /// and, when a target cannot be served even alone, which.
  std::string infeasibility;
  SolveStatistics statistics;
};

/// Searches plans over the targets `ids` (the others are served by them). Deterministic for a
/// fixed seed and thread count when stopped by the iteration limit. Throws
/// std::invalid_argument for bad fleet options (no vehicle, an unknown objective, a route limit
/// not > 0).
FleetOutcome fleet_search(const Instance& instance, const std::vector<int>& ids,
                          const SolveOptions& options, heuristic::SearchClock& clock);

}  // namespace tspcn::fleet
