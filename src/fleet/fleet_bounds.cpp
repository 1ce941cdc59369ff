#include "fleet/fleet_bounds.hpp"

#include <algorithm>

namespace tspcn::fleet {

double lone_route_length(const PlanLegs& legs, int id) {
  return legs.through(id, legs.ends().head(), legs.ends().tail()).cost;
}

double fleet_lower_bound(const PlanLegs& legs, const std::vector<int>& stops,
                         const Objective& objective, double single, double upper) {
  double lone = 0.0;
  for (int id : stops) lone = std::max(lone, lone_route_length(legs, id));
  const int k = objective.vehicles();
  const RouteEnds& ends = legs.ends();
  double sum = single;
  const Instance& instance = legs.instance();
  if (k > 1) {
    if (ends.head() && ends.tail() && *ends.head() == *ends.tail()) {
      // a depot: sum >= single
    } else if (ends.head() && ends.tail()) {
      sum = std::max(single - (k - 1) * distance(*ends.head(), *ends.tail()),
                     gap_forest_bound(instance, stops, {*ends.head(), *ends.tail()}, 1, upper));
    } else if (ends.head() || ends.tail()) {
      const Point fixed = ends.head() ? *ends.head() : *ends.tail();
      sum = std::max(0.5 * single, gap_forest_bound(instance, stops, {fixed}, 1, upper));
    } else {  // paths free at both ends, or cycles without a depot (each at least a path)
      sum = gap_forest_bound(instance, stops, {}, k, upper);
    }
  }
  sum = std::max(sum, lone);
  return objective.is_max() ? std::max(sum / k, lone) : sum;
}

}  // namespace tspcn::fleet
