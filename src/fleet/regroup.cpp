#include "fleet/regroup.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::fleet {

std::vector<int> regroup(Plan& plan, const Objective& objective, const PlanLegs& legs,
                         const heuristic::NeighborLists& neighbors, int count,
                         std::mt19937_64& rng) {
  const int k = static_cast<int>(plan.routes.size());
  std::vector<int> route_of(legs.instance().size(), -1);
  std::vector<int> all;
  int longest = 0;
  for (int r = 0; r < k; ++r) {
    for (int id : plan.routes[r].stops) route_of[id] = r, all.push_back(id);
    if (plan.routes[r].length > plan.routes[longest].length) longest = r;
  }
  if (all.empty()) return {};
  const std::vector<int>& pool =
      rng() % 2 == 0 && !plan.routes[longest].stops.empty() ? plan.routes[longest].stops : all;
  const int seed = pool[rng() % pool.size()];
  // The group: the seed, its neighbours, theirs, ... (breadth first) up to count.
  std::vector<int> group{seed};
  std::vector<char> taken(route_of.size(), 0);
  taken[seed] = 1;
  for (std::size_t next = 0; next < group.size() && static_cast<int>(group.size()) < count; ++next)
    for (int nb : neighbors.of(group[next]))
      if (!taken[nb] && route_of[nb] >= 0 && static_cast<int>(group.size()) < count)
        taken[nb] = 1, group.push_back(nb);
  std::vector<char> changed(k, 0);
  for (int r = 0; r < k; ++r) {
    VehicleRoute& route = plan.routes[r];
    VehicleRoute kept;
    for (std::size_t i = 0; i < route.stops.size(); ++i)
      if (!taken[route.stops[i]])
        kept.stops.push_back(route.stops[i]), kept.points.push_back(route.points[i]);
    if (kept.stops.size() == route.stops.size()) continue;
    changed[r] = 1;
    route.stops = std::move(kept.stops);
    route.points = std::move(kept.points);
    route.length = legs.ends().length(route.points);
    route.lateness = legs.schedule().lateness(route.stops, route.points);
  }
  std::shuffle(group.begin(), group.end(), rng);
  std::vector<double> lengths(k), lateness(k);
  const Schedule& timing = legs.schedule();
  VehicleRoute candidate;  // with timing: a route with id put in
  for (int id : group) {
    for (int r = 0; r < k; ++r) lengths[r] = plan.routes[r].length;
    for (int r = 0; r < k; ++r) lateness[r] = plan.routes[r].lateness;
    Score best{std::numeric_limits<double>::infinity(), 0.0, 0.0};
    int best_route = -1, best_at = -1;
    Detour best_detour{};
    bool tried_empty = false;
    for (int r = 0; r < k; ++r) {
      const VehicleRoute& route = plan.routes[r];
      if (route.stops.empty() && tried_empty) continue;
      tried_empty = tried_empty || route.stops.empty();
      for (int j = 0; j <= static_cast<int>(route.stops.size()); ++j) {
        const Detour d = legs.insertion(route, id, j);
        lengths[r] = route.length + d.cost;
        lateness[r] = 0.0;  // lateness only adds: the length decides first
        Score s = objective.score(lengths, lateness);
        if (timing.active() && (best_route < 0 || Objective::better(s, best))) {
          candidate.stops = route.stops, candidate.points = route.points;
          candidate.stops.insert(candidate.stops.begin() + j, id);
          candidate.points.insert(candidate.points.begin() + j, d.point);
          lateness[r] = timing.lateness(candidate.stops, candidate.points);
          s = objective.score(lengths, lateness);
        }
        lengths[r] = route.length;
        lateness[r] = route.lateness;
        if (best_route < 0 || Objective::better(s, best))
          best = s, best_route = r, best_at = j, best_detour = d;
      }
    }
    VehicleRoute& route = plan.routes[best_route];
    route.stops.insert(route.stops.begin() + best_at, id);
    route.points.insert(route.points.begin() + best_at, best_detour.point);
    route.length += best_detour.cost;
    route.lateness = timing.lateness(route.stops, route.points);
    changed[best_route] = 1;
  }
  std::vector<int> out;
  for (int r = 0; r < k; ++r)
    if (changed[r]) out.push_back(r);
  return out;
}

}  // namespace tspcn::fleet
