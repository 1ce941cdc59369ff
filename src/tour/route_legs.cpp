#include "tour/route_legs.hpp"

#include <limits>

namespace tspcn::tour {

Detour detour_on_leg(const Route& route, const Target& target, int a, Point pa, int b, Point pb) {
  if (route.closed()) return target.shape().best_point_between(pa, pb);
  if (route.locked(a, b)) return {Point{}, std::numeric_limits<double>::infinity()};
  return detour_on_path_leg(route, target, a, pa, b, pb);
}

Detour detour_on_path_leg(const Route& route, const Target& target, int a, Point pa, int b,
                          Point pb) {
  const int free_node = route.free_node();
  if (a == free_node || b == free_node) {  // only the leg from the other end is new
    const Point from = a == free_node ? pb : pa;
    const Point q = target.shape().project(from);
    return {q, distance(from, q)};
  }
  return target.shape().best_point_between(pa, pb);
}

double detour_at_least(const Route& route, const Target& target, int a, Point pa, int b, Point pb) {
  if (route.closed()) return target.shape().detour_at_least(pa, pb);
  if (route.locked(a, b)) return std::numeric_limits<double>::infinity();
  const int free_node = route.free_node();
  if (a == free_node || b == free_node) return 0.0;  // that detour is one distance: cheap anyway
  return target.shape().detour_at_least(pa, pb);
}

Detour detour_on_leg_below(const Route& route, const Target& target, int a, Point pa, int b,
                           Point pb, double limit) {
  if (detour_at_least(route, target, a, pa, b, pb) >= limit)
    return {Point{}, std::numeric_limits<double>::infinity()};
  return detour_on_leg(route, target, a, pa, b, pb);
}

double distance_to_leg(const Route& route, const Target& target, int a, Point pa, int b, Point pb) {
  if (route.no_leg(a, b)) return std::numeric_limits<double>::infinity();
  return target.shape().distance_to_segment(pa, pb);
}

}  // namespace tspcn::tour
