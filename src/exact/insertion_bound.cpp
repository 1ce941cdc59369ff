#include "exact/insertion_bound.hpp"

#include "geometry/point_between.hpp"
#include "tour/order_certificate.hpp"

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
  for (std::size_t k = 0; k < m; ++k) legs_[k] = unit(tour[k + 1 == m ? 0 : k + 1] - tour[k]);
  const Target& t = instance[target];
  const Point origin = instance[order.front()].anchor();
  for (std::size_t p = 0; p < m; ++p) {
    const Point a = tour[p], b = tour[p + 1 == m ? 0 : p + 1];
    const Point q = geometry::best_point_between(t, a, b).point;
    points_[p] = q;
    // The child's order: order[0..p], target, order[p+1..m-1]; leg k leaves point k.
    for (std::size_t k = 0, c = 0; k < m; ++k, ++c) {
      shapes_[c] = &instance[order[k]].shape();
      directions_[c] = legs_[k];
      if (k == p) {
        directions_[c] = unit(q - a);
        ++c;
        shapes_[c] = &t.shape();
        directions_[c] = unit(b - q);
      }
    }
    bounds_[p] = tour::certified_bound(shapes_, directions_, origin);
  }
}

}  // namespace tspcn::exact
