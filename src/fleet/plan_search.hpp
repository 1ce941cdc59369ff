// The iterated local search on plans (the fleet search's third step): regroup a group of nearby
// targets (regroup.hpp), then the moves between and within routes (inter_route_descent.hpp); a
// plan at most 1 % worse than the current one (shrinking to 0 over the budget) is accepted every
// other iteration, and after 100 iterations without a new best the search returns to the best.
// With several threads, one such search (an island) per thread, each from its own seed; every
// kPlanEpochIterations iterations they all go on from the best plan (ties: the lowest island),
// so a fixed seed, thread count and iteration limit give one plan.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "fleet/plan.hpp"
#include "fleet/plan_legs.hpp"
#include "fleet/route_optimizer.hpp"
#include "heuristic/neighbor_lists.hpp"
#include "heuristic/search_clock.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::fleet {

inline constexpr long kPlanEpochIterations = 50;  // iterations of each island between exchanges

/// What the search on plans shares between its islands (all read only, but the clock's
/// progress report, which island 0 alone makes).
struct PlanSearchContext {
  const Objective& objective;
  const PlanLegs& legs;
  const heuristic::NeighborLists& neighbors;
  int stops = 0;  // the targets the plans visit
  const SolveOptions& options;
  heuristic::SearchClock& clock;
  double reserve = 0.0;  // seconds of the time limit kept for what follows (the polish)
};

struct PlanSearchOutcome {
  Plan best;
  Score score;
  std::string stop_reason;
  long iterations = 0;                         // of all islands
  long improvements = 0;                       // new best plans of any island
  long optimizer_calls = 0, newton_steps = 0;  // of islands 1, 2, ... (island 0's: its optimizer)
};

/// Searches plans from `start` on `threads` islands. Island 0 uses `optimizer` and `rng` (so
/// that one thread is the plain search, going on with the caller's random numbers).
PlanSearchOutcome search_plans(const PlanSearchContext& context, const Plan& start,
                               RouteOptimizer& optimizer, std::mt19937_64& rng, int threads);

}  // namespace tspcn::fleet
