// Exact search for tiny instances: every visiting order, each solved by the fixed-order
// optimizer. The smallest order bound is a proven lower bound on the optimum.
#pragma once

#include <vector>

#include "heuristic/iterated_local_search.hpp"

namespace tspcn::heuristic {

/// Largest number of targets enumerated ((n-1)!/2 orders: 2520 for 8).
constexpr std::size_t kMaxEnumerated = 8;

/// Requires ids.size() <= kMaxEnumerated.
SearchOutcome enumerate_orders(const Instance& instance, const std::vector<int>& ids);

}  // namespace tspcn::heuristic
