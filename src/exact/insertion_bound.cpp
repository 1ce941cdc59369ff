#include "exact/insertion_bound.hpp"

#include <limits>

#include "tour/order_certificate.hpp"
#include "tour/route_legs.hpp"

namespace tspcn::exact {
namespace {

Point unit(Point a) {
  const double n = norm(a);
  return n > 0.0 ? (1.0 / n) * a : Point{};
}

}  // namespace

void InsertionBounds::compute(const Instance& instance, const std::vector<int>& order,
                              const std::vector<Point>& tour, int target) {
  const std::size_t m = order.size();
  bounds_.assign(m, 0.0);
  points_.assign(m, Point{});
  shapes_.resize(m + 1);
  directions_.resize(m + 1);
  legs_.resize(m);
  // An open route's break has no legs: their directions are zero.
  const Route& route = instance.route();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = k + 1 == m ? 0 : k + 1;
    legs_[k] = route.no_leg(order[k], order[j]) ? Point{} : unit(tour[j] - tour[k]);
  }
  const Target& t = instance[target];
  const Point origin = instance[order.front()].anchor();
  for (std::size_t p = 0; p < m; ++p) {
    const std::size_t pj = p + 1 == m ? 0 : p + 1;
    const Point a = tour[p], b = tour[pj];
    if (route.locked(order[p], order[pj])) {  // no child there
      bounds_[p] = std::numeric_limits<double>::infinity();
      continue;
    }
    const Point q = tour::detour_on_leg(route, t, order[p], a, order[pj], b).point;
    points_[p] = q;
    const bool after_free = order[p] == route.free_node();
    const bool before_free = order[pj] == route.free_node();
    // The child's order: order[0..p], target, order[p+1..m-1]; leg k leaves point k.
    for (std::size_t k = 0, c = 0; k < m; ++k, ++c) {
      shapes_[c] = &instance[order[k]].shape();
      directions_[c] = legs_[k];
      if (k == p) {
        directions_[c] = after_free ? Point{} : unit(q - a);
        ++c;
        shapes_[c] = &t.shape();
        directions_[c] = before_free ? Point{} : unit(b - q);
      }
    }
    bounds_[p] = tour::certified_bound(shapes_, directions_, origin);
  }
}

}  // namespace tspcn::exact
