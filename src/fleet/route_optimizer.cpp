#include "fleet/route_optimizer.hpp"

#include <algorithm>
#include <vector>

#include "heuristic/enumeration.hpp"
#include "heuristic/iterated_local_search.hpp"

namespace tspcn::fleet {

RouteOptimizer::RouteOptimizer(const Instance& instance, const RouteEnds& ends,
                               const Schedule& schedule)
    : instance_(&instance), ends_(&ends), schedule_(&schedule), optimizer_(instance) {}

bool RouteOptimizer::takes(const VehicleRoute& route, double length, double lateness) {
  return lateness < route.lateness || (lateness <= route.lateness && length < route.length);
}

void RouteOptimizer::optimize_points(VehicleRoute& route) {
  route.length = ends_->length(route.points);
  route.lateness = schedule_->lateness(route.stops, route.points);
  if (route.stops.empty()) return;
  const std::vector<int> cycle = ends_->cycle(route.stops);
  std::vector<Point> warm;
  warm.reserve(cycle.size());
  std::size_t next = 0;
  for (int id : cycle)
    warm.push_back((*instance_)[id].is_stop() ? route.points[next++] : (*instance_)[id].anchor());
  const OrderOptimum r = optimizer_.solve(cycle, warm);
  ++calls_;
  steps_ += r.newton_steps;
  std::vector<Point> points;
  points.reserve(route.stops.size());
  for (std::size_t k = 0; k < cycle.size(); ++k)
    if ((*instance_)[cycle[k]].is_stop()) points.push_back(r.points[k]);
  const double length = ends_->length(points);
  const double lateness = schedule_->lateness(route.stops, points);
  if (takes(route, length, lateness))
    route.points = std::move(points), route.length = length, route.lateness = lateness;
}

void RouteOptimizer::polish(VehicleRoute& route, long iterations, std::uint64_t seed,
                            const heuristic::SearchClock& clock, const SolveOptions& options) {
  if (route.stops.size() < 2 || clock.out_of_time()) return;
  // The route's own instance: its own nodes where the instance has them, then its stops.
  const Instance& inst = *instance_;
  const Route& model = inst.route();
  std::vector<Target> targets;
  std::vector<int> original;  // sub-instance id -> instance id
  const bool lead = inst.has_depot() || model.start() >= 0;
  if (lead) targets.push_back(inst[0]), original.push_back(0);
  for (int id : route.stops) targets.push_back(inst[id]), original.push_back(id);
  if (model.end() >= 0) targets.push_back(inst[model.end()]), original.push_back(model.end());
  const Instance sub(std::move(targets), inst.dimension(), inst.name(), !model.closed());
  std::vector<int> ids(sub.size());
  for (std::size_t i = 0; i < sub.size(); ++i) ids[i] = static_cast<int>(i);

  heuristic::SearchOutcome out;
  if (ids.size() <= heuristic::kMaxEnumerated) {
    out = heuristic::enumerate_orders(sub, ids);
  } else {
    SolveOptions o;
    o.seed = seed;
    o.max_iterations = iterations;
    o.time_limit =
        options.time_limit > 0.0 ? std::max(1e-3, options.time_limit - clock.seconds()) : 0.0;
    o.stop = options.stop;
    o.progress_interval = 0.0;
    std::vector<int> path;  // the route's order in sub ids
    if (lead) path.push_back(0);
    for (std::size_t k = 0; k < route.stops.size(); ++k)
      path.push_back(static_cast<int>(k) + (lead ? 1 : 0));
    if (model.end() >= 0)
      path.push_back(static_cast<int>(sub.size()) - 1 - (sub.route().free_node() >= 0 ? 1 : 0));
    o.initial_order = sub.route().cycle_of(path);
    heuristic::SearchClock sub_clock(o, heuristic::SearchClock::Clock::now());
    out = heuristic::iterated_local_search(sub, ids, o, sub_clock);
  }
  calls_ += out.statistics.optimizer_calls;
  steps_ += out.statistics.newton_steps;
  std::vector<int> position(sub.size(), -1);
  for (std::size_t k = 0; k < out.order.size(); ++k) position[out.order[k]] = static_cast<int>(k);
  VehicleRoute better;
  for (int id : sub.route().path_of(out.order)) {
    const int k = position[id];
    if (!sub[id].is_stop()) continue;
    better.stops.push_back(original[id]);
    better.points.push_back(out.points[k]);
  }
  better.length = ends_->length(better.points);
  better.lateness = schedule_->lateness(better.stops, better.points);
  if (better.stops.size() == route.stops.size() && takes(route, better.length, better.lateness))
    route = std::move(better);
}

}  // namespace tspcn::fleet
