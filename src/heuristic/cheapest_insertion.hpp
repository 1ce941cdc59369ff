// A first visiting order by cheapest insertion: start from the convex hull of the centres, then
// insert, one at a time, the target whose detour is least (through its disk, between the centres
// of the tour's neighbours). A target's detour is tried on the legs next to its candidate
// neighbours (all legs while none is on the tour): O(n k log n) for k neighbours.
#pragma once

#include <vector>

#include "heuristic/neighbor_lists.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// The ids in the order that cheapest insertion from the convex hull of their centres (x, y)
/// builds; ties go to the lower id, so the order is deterministic. `neighbors` covers the ids
/// (the targets it names that are not among them are left out).
std::vector<int> cheapest_insertion_order(const Instance& instance, const std::vector<int>& ids,
                                          const NeighborLists& neighbors);

}  // namespace tspcn::heuristic
