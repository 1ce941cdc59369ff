// A first order for an open route: a closed order of the stops cut open where the route's ends
// fit best.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// The route's cycle (route.hpp) made from a closed order of stops, judged by the anchors: a
/// fixed start or end goes on the leg where its detour is least, the free-end node next to it on
/// its longer side; both ends fixed cut the leg where the two new legs cost least; both free put
/// F on the longest leg. A closed route's order is returned as it is.
std::vector<int> open_route(const Instance& instance, const std::vector<int>& closed_order);

}  // namespace tspcn::heuristic
