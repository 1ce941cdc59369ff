// Certified lower bounds on a fleet's objective, from a lower bound on the single route through
// every target (the exact method's, time-limited) and from the targets one vehicle alone must
// reach (docs/fleets.md derives each):
//   depot (closed routes)      sum >= single;                        max >= max(single / K, ...)
//   fixed start and end S, E   sum >= max(single - (K-1)|SE|, tree);  max >= max(that / K, ...)
//   one fixed end, one free    sum >= max(single / 2, tree) (K > 1);  max >= max(that / K, ...)
//   both ends free, or cycles
//   without a depot (K > 1)    sum >= forest;                        max >= max(forest / K, ...)
// where "..." is lone and, with K > 1, shared (shared_route_bound: two of any K + 1 targets, three
// of any 2K + 1 share a route), forest is gap_forest_bound's bound on K paths over the gaps between
// the stops (the routes' legs, a cycle's less one, form a forest of at most K trees, each leg at
// least its two targets' gap), tree the same with the fixed points S and E (or the one fixed end)
// in one tree, lone is the longest of the shortest routes that serve one target alone (a depot:
// twice its distance from the depot), and every bound is at least lone. With one vehicle the bound
// is single itself.
#pragma once

#include <vector>

#include "fleet/forest_bound.hpp"
#include "fleet/plan.hpp"
#include "fleet/plan_legs.hpp"

namespace tspcn::fleet {

/// The shortest route serving target `id` alone (from the head, to the tail).
double lone_route_length(const PlanLegs& legs, int id);

/// A certified lower bound on the longest of at most k routes that together visit every one of
/// `stops`: of any k + 1 targets two share a route, of any 2k + 1 three do, and that route is at
/// least the shortest through them (from gaps, and the distances from the head and to the tail);
/// the targets chosen greedily far apart, the least over their pairs (triples). 0 with at most k
/// stops or above kLargestForest.
double shared_route_bound(const PlanLegs& legs, const std::vector<int>& stops, int k);

/// The bound on the objective from `single`, a certified lower bound on the single route
/// through the stops; `upper` is the total length of a plan's routes (it sizes the forest
/// bound's steps only).
double fleet_lower_bound(const PlanLegs& legs, const std::vector<int>& stops,
                         const Objective& objective, double single, double upper);

}  // namespace tspcn::fleet
