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
  legs_.resize(m);
  // An open route's break has no legs: their directions are zero.
  const Route& route = instance.route();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = k + 1 == m ? 0 : k + 1;
    legs_[k] = route.no_leg(order[k], order[j]) ? Point{} : unit(tour[j] - tour[k]);
  }
  const Target& t = instance[target];
  const Point origin = instance[order.front()].anchor();
  if (m >= 2) {
    for (std::size_t k = 0; k < m; ++k) shapes_[k] = &instance[order[k]].shape();
    certificate_.set(std::span<const Shape* const>(shapes_.data(), m),
                     std::span<const Point>(legs_.data(), m), origin);
  }
  for (std::size_t p = 0; p < m; ++p) {
    const std::size_t pj = p + 1 == m ? 0 : p + 1;
    const Point a = tour[p], b = tour[pj];
    if (route.locked(order[p], order[pj])) {  // no child there
      bounds_[p] = std::numeric_limits<double>::infinity();
      continue;
    }
    const Point q = tour::detour_on_leg(route, t, order[p], a, order[pj], b).point;
    points_[p] = q;
    // The child's order: order[0..p], target, order[p+1..m-1]: the leg leaving p now goes to q
    // and on from q to p + 1.
    const Point into = order[p] == route.free_node() ? Point{} : unit(q - a);
    const Point out_of = order[pj] == route.free_node() ? Point{} : unit(b - q);
    if (m >= 2) {
      bounds_[p] = certificate_.split(p, t.shape(), into, out_of);
      continue;
    }
    const Shape* two[] = {&instance[order[0]].shape(), &t.shape()};
    const Point legs[] = {into, out_of};
    bounds_[p] = tour::certified_bound(two, legs, origin);
  }
}

}  // namespace tspcn::exact
