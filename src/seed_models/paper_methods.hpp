// The paper's solution methods, run through CBC (internal; reached through tspcn::solve):
//   two-phase      T1 (generalised TSP over arc midpoints) then T2 (points inside the sectors),
//                  then, by default, the order's points re-optimised without the sector bounds;
//   cutting-plane  TSP on the circle centres as an assignment integer program, a subtour cut
//                  added for every subtour and the program solved again until one tour remains,
//                  then the points optimised for that order.
#pragma once

#include <functional>
#include <vector>

#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::seed_models {

/// A visiting order of every target to start CBC from, given the seconds it may take (the caller
/// runs the default heuristic: the paper's methods do not call solve() themselves).
using StartOrder = std::function<std::vector<int>(double seconds)>;

/// With options.milp.heuristic_start, CBC's first tour comes from `start_order`.
SolveResult solve_two_phase(const Instance& instance, const SolveOptions& options,
                            const heuristic::SearchClock& clock, const StartOrder& start_order);

SolveResult solve_cutting_plane(const Instance& instance, const SolveOptions& options,
                                const heuristic::SearchClock& clock);

}  // namespace tspcn::seed_models
