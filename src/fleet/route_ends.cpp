#include "fleet/route_ends.hpp"

namespace tspcn::fleet {

RouteEnds::RouteEnds(const Instance& instance) : instance_(&instance) {
  const Route& route = instance.route();
  if (route.closed()) {
    if (instance.has_depot()) head_ = tail_ = instance[0].anchor(), own_.push_back(0);
    cyclic_ = !instance.has_depot();
  } else {
    if (route.start() >= 0) head_ = instance[route.start()].anchor(), own_.push_back(route.start());
    if (route.end() >= 0) tail_ = instance[route.end()].anchor(), own_.push_back(route.end());
    if (route.free_node() >= 0) own_.push_back(route.free_node());
  }
}

double RouteEnds::length(std::span<const Point> points) const {
  if (points.empty()) return 0.0;
  double total = 0.0;
  if (head_) total += distance(*head_, points.front());
  for (std::size_t k = 1; k < points.size(); ++k) total += distance(points[k - 1], points[k]);
  if (tail_) total += distance(points.back(), *tail_);
  if (cyclic_ && points.size() > 1) total += distance(points.back(), points.front());
  return total;
}

std::vector<int> RouteEnds::cycle(std::span<const int> stops) const {
  const Route& route = instance_->route();
  std::vector<int> path;
  path.reserve(stops.size() + 3);
  if (route.closed()) {
    if (instance_->has_depot()) path.push_back(0);
    path.insert(path.end(), stops.begin(), stops.end());
    return path;
  }
  if (route.start() >= 0) path.push_back(route.start());
  path.insert(path.end(), stops.begin(), stops.end());
  if (route.end() >= 0) path.push_back(route.end());
  return route.cycle_of(path);
}

}  // namespace tspcn::fleet
