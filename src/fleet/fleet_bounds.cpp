#include "fleet/fleet_bounds.hpp"

#include <algorithm>

namespace tspcn::fleet {

double lone_route_length(const PlanLegs& legs, int id) {
  return legs.through(id, legs.ends().head(), legs.ends().tail()).cost;
}

double fleet_lower_bound(const PlanLegs& legs, const std::vector<int>& stops,
                         const Objective& objective, double single) {
  double lone = 0.0;
  for (int id : stops) lone = std::max(lone, lone_route_length(legs, id));
  const int k = objective.vehicles();
  const RouteEnds& ends = legs.ends();
  double sum = single;
  if (k > 1) {
    if (ends.head() && ends.tail())
      sum = single - (k - 1) * distance(*ends.head(), *ends.tail());
    else
      sum = 0.5 * single;  // one end free (fleets without either are refused)
  }
  sum = std::max(sum, lone);
  return objective.is_max() ? std::max(sum / k, lone) : sum;
}

}  // namespace tspcn::fleet
