#include "tour/points_inside.hpp"

#include <cmath>

namespace tspcn::tour {

int move_points_inside(const Instance& instance, Tour& tour) {
  int moved = 0;
  for (std::size_t k = 0; k < tour.order.size(); ++k) {
    const Shape& shape = instance[tour.order[k]].shape();
    Point& p = tour.points[k];
    if (shape.contains(p)) continue;
    const Point a = shape.anchor();
    Point inside = a;  // s = 0: the anchor, strictly inside
    for (int e = 40; e >= 1; --e) {
      const double s = 1.0 - std::ldexp(1.0, -e);
      const Point q = a + s * (p - a);
      if (shape.contains(q)) {
        inside = q;
        break;
      }
    }
    p = inside;
    ++moved;
  }
  if (moved > 0) tour.length = tour.open ? path_length(tour.points) : closed_length(tour.points);
  return moved;
}

}  // namespace tspcn::tour
