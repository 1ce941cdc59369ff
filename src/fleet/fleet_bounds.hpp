// Certified lower bounds on a fleet's objective, from a lower bound on the single route through
// every target (the exact method's, time-limited) and from the targets one vehicle alone must
// reach (docs/fleets.md derives each):
//   depot (closed routes)      sum >= single;              max >= max(single / K, lone)
//   fixed start and end S, E   sum >= single - (K-1)|SE|;  max >= max(that / K, lone)
//   one fixed end, one free    sum >= single / 2 (K > 1);  max >= max(that / K, lone)
//   both ends free, or cycles
//   without a depot (K > 1)    sum >= forest;              max >= forest / K
// where forest is the least spanning forest of at most K trees over the gaps between the stops
// (the routes' legs, a cycle's less one, form such a forest, each leg at least its two
// targets' gap), lone is the
// longest of the shortest routes that serve one target alone (a depot: twice its distance from
// the depot), and every bound is at least lone. With one vehicle the bound is single itself.
#pragma once

#include <vector>

#include "fleet/plan.hpp"
#include "fleet/plan_legs.hpp"

namespace tspcn::fleet {

/// Above this many stops the spanning forest (O(n^2)) is not computed: its bound is 0.
constexpr std::size_t kLargestForest = 5000;

/// A certified lower bound on the total length of at most k paths that together visit every one
/// of `stops`: the least spanning forest of at most k trees over gap_between (0 above
/// kLargestForest stops or with at most k of them).
double spanning_forest_bound(const Instance& instance, const std::vector<int>& stops, int k);

/// The shortest route serving target `id` alone (from the head, to the tail).
double lone_route_length(const PlanLegs& legs, int id);

/// The bound on the objective from `single`, a certified lower bound on the single route
/// through the stops.
double fleet_lower_bound(const PlanLegs& legs, const std::vector<int>& stops,
                         const Objective& objective, double single);

}  // namespace tspcn::fleet
