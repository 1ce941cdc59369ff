// Dominated targets: a target that wholly contains another target needs no point of its own.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::geometry {

/// For each target, the index of a target it contains (whose point always lies inside it), or -1
/// for targets kept in the search. Chains are resolved: the index returned is itself kept.
/// Among identical targets the lowest index is kept. O(n log n + pairs checked) via a grid.
std::vector<int> find_dominating_children(const Instance& instance);

}  // namespace tspcn::geometry
