// Brute force for the fleet tests: the best objective over every assignment of n stops to at
// most K routes, given the best route of every subset of the stops.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::testing_fleet {

/// The best "sum" or "max" over every assignment of the instance's stops to at most K routes
/// whose routes are within the fleet's route limit (infinity when none is). route_of(chosen): the
/// best route through the chosen stops (sorted by id, never empty; infinity when no route
/// through them is allowed); a route without stops is 0.
inline double best_over_assignments(const Instance& inst, const FleetOptions& fleet,
                                    const std::function<double(std::vector<int>)>& route_of) {
  std::vector<int> stops;
  for (std::size_t i = 0; i < inst.size(); ++i)
    if (inst[i].is_stop()) stops.push_back(static_cast<int>(i));
  const int n = static_cast<int>(stops.size());
  std::vector<double> route(1u << n, 0.0);
  for (unsigned s = 1; s < route.size(); ++s) {
    std::vector<int> chosen;
    for (int i = 0; i < n; ++i)
      if (s >> i & 1u) chosen.push_back(stops[i]);
    route[s] = route_of(std::move(chosen));
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> label(n, 0);
  for (;;) {
    std::vector<unsigned> subset(fleet.vehicles, 0);
    for (int i = 0; i < n; ++i) subset[label[i]] |= 1u << i;
    double value = 0.0;
    bool within = true;
    for (unsigned s : subset) {
      const double l = route[s];
      within = within && l <= fleet.max_route_length;
      value = fleet.objective == "max" ? std::max(value, l) : value + l;
    }
    if (within) best = std::min(best, value);
    int i = 0;
    while (i < n && ++label[i] == fleet.vehicles) label[i++] = 0;
    if (i == n) break;
  }
  return best;
}

}  // namespace tspcn::testing_fleet
