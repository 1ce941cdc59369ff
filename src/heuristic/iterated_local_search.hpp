// The default method: a first order by cheapest insertion (a Hilbert-curve order above 10,000
// targets), local search (2-opt, Or-opt) alternated with point re-optimisation and skeleton
// rounds, then iterated local search (local double bridges and ruin-and-recreate, a skeleton
// search every 30 iterations; islands in parallel with several threads, a population taking turns
// with a crossover in one thread) until the stopping rule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::heuristic {

struct SearchOutcome {
  std::vector<int> order;     ///< the kept targets in visiting order
  std::vector<Point> points;  ///< points[k] for order[k]
  double length = 0.0;
  double order_lower_bound = 0.0;  ///< certified bound for this order
  std::string stop_reason;
  SolveStatistics statistics;
};

/// Island i's seed (of parallel searches, a population's members): island 0 keeps the user's
/// seed, so that one thread is the plain search.
inline std::uint64_t island_seed(std::uint64_t seed, int island) {
  return seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(island);
}

/// Searches over the targets `ids` (the others are served by them). Deterministic for a fixed
/// seed when stopped by the iteration limit.
SearchOutcome iterated_local_search(const Instance& instance, const std::vector<int>& ids,
                                    const SolveOptions& options, SearchClock& clock);

}  // namespace tspcn::heuristic
