// The default method: a space-filling-curve order, local search with the points re-optimised,
// then iterated local search (local segment swaps) until the stopping rule.
#pragma once

#include <string>
#include <vector>

#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve.hpp"

namespace tspcn::heuristic {

struct SearchOutcome {
  std::vector<int> order;     ///< the kept targets in visiting order
  std::vector<Point> points;  ///< points[k] for order[k]
  double length = 0.0;
  double order_lower_bound = 0.0;  ///< certified bound for this order
  std::string stop_reason;
  SolveStatistics statistics;
};

/// Searches over the targets `ids` (the others are served by them). Deterministic for a fixed
/// seed when stopped by the iteration limit.
SearchOutcome iterated_local_search(const Instance& instance, const std::vector<int>& ids,
                                    const SolveOptions& options, SearchClock& clock);

}  // namespace tspcn::heuristic
