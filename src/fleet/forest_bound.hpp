// A certified lower bound on routes from the gaps between their targets, for fleets whose routes
// share no point (or share only a fixed start or a fixed end), where the single route's bound
// says little (docs/fleets.md, "The lower bound"):
//  - Any route through every target, cut down to a subset of the targets (each visited where the
//    route visits it), is no longer, and each of its legs is at least the gap between the two
//    targets it joins (gap_between). So a bound over a subset is a bound over all of them, and a
//    subset of targets far apart from each other often gives more than all of them, whose
//    overlaps make most gaps 0.
//  - The legs of at most K paths (of K cycles, each less one leg) form a spanning forest of at
//    most K trees with every target on at most two legs; with fixed points (a start or an end
//    every route leaves from or comes to) the legs and those points form one spanning tree.
//    The least such forest is the minimum spanning tree less its K - 1 longest edges; with
//    penalties pi >= 0 on the targets (legs cost gap + pi_u + pi_v, less 2 sum pi) it stays a
//    bound, and a subgradient search on pi (Held and Karp's) raises it.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::fleet {

/// Above this many stops the forest bound (O(n^2) a step) is not computed: it is 0.
constexpr std::size_t kLargestForest = 5000;

/// A certified lower bound on the total length of routes that together visit every one of
/// `stops`: at most `trees` paths (fixed empty), or routes that each leave from or come to one of
/// `fixed` (then trees must be 1). `upper` is the length of such routes (a known plan's), used to
/// size the subgradient steps only. 0 above kLargestForest stops.
double gap_forest_bound(const Instance& instance, const std::vector<int>& stops,
                        const std::vector<Point>& fixed, int trees, double upper);

}  // namespace tspcn::fleet
