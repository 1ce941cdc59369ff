#include "fleet/fleet_bounds.hpp"

#include <algorithm>
#include <functional>
#include <limits>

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
    else if (ends.head() || ends.tail())
      sum = 0.5 * single;
    else  // paths free at both ends, or cycles without a depot (each at least a path)
      sum = spanning_forest_bound(legs.instance(), stops, k);
  }
  sum = std::max(sum, lone);
  return objective.is_max() ? std::max(sum / k, lone) : sum;
}

double spanning_forest_bound(const Instance& instance, const std::vector<int>& stops, int k) {
  const std::size_t n = stops.size();
  if (n <= static_cast<std::size_t>(std::max(k, 1)) || n > kLargestForest) return 0.0;
  // Prim's minimum spanning tree on the gaps between the stops, O(n^2).
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> nearest(n, inf), edges;
  std::vector<char> in(n, 0);
  edges.reserve(n - 1);
  std::size_t next = 0;
  double reach = 0.0;
  for (int id : stops) reach = std::max(reach, instance[id].reach());
  for (std::size_t added = 0; added < n; ++added) {
    const std::size_t v = next;
    in[v] = 1;
    if (added > 0) edges.push_back(nearest[v]);
    double least = inf;
    for (std::size_t w = 0; w < n; ++w) {
      if (in[w]) continue;
      nearest[w] = std::min(nearest[w], gap_between(instance[stops[v]], instance[stops[w]]));
      if (nearest[w] < least) least = nearest[w], next = w;
    }
  }
  // The forest: the tree without its k - 1 longest edges.
  std::sort(edges.begin(), edges.end(), std::greater<>());
  double forest = 0.0;
  for (std::size_t e = static_cast<std::size_t>(k - 1); e < edges.size(); ++e) forest += edges[e];
  // Each gap is a few roundings of distances up to the instance's diameter plus two reaches.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double allowance =
      16.0 * eps * static_cast<double>(n) * (instance.diameter() + 2.0 * reach);
  return std::max(0.0, forest - allowance);
}

}  // namespace tspcn::fleet
