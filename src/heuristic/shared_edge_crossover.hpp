// The population's crossover: the child keeps every edge its two parents share, and the paths
// those edges form are joined again greedily, each time to the nearest free end (a nearest-
// neighbour tour over the paths). Like Freisleben & Merz's distance-preserving crossover, but the
// joins may reuse a parent's edge: measured better here (search_parameters.hpp).
#pragma once

#include <random>
#include <vector>

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/tour_state.hpp"

namespace tspcn::heuristic {

/// The child's visiting order of the targets of `a` (`b` holds the same targets): `a`'s paths of
/// edges shared with `b` (either direction), a random one first as in `a`, then each time the
/// path with the end nearest to the last target (by `a`'s points; the neighbour lists first,
/// then all paths), entered at that end. Empty when the parents are the same cycle. An open
/// route's locked edge is in both parents, so it stays.
std::vector<int> shared_edge_crossover(const TourState& a, const TourState& b,
                                       const NeighborLists& neighbors, std::mt19937_64& rng);

}  // namespace tspcn::heuristic
