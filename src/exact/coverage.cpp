#include "exact/coverage.hpp"

#include <algorithm>
#include <limits>

#include "tour/route_legs.hpp"

namespace tspcn::exact {

double distance_to_tour(const Instance& instance, const Target& target, std::span<const int> order,
                        std::span<const Point> points) {
  const std::size_t m = points.size();
  double best = std::numeric_limits<double>::infinity();
  if (m == 1) return target.distance_to(points[0]);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = k + 1 == m ? 0 : k + 1;
    best = std::min(best, tour::distance_to_leg(instance.route(), target, order[k], points[k],
                                                order[j], points[j]));
    if (best == 0.0) break;
  }
  return best;
}

int farthest_untouched(const Instance& instance, std::span<const int> candidates,
                       std::span<const int> order, std::span<const Point> points,
                       double tolerance) {
  int best = -1;
  double best_distance = tolerance;
  for (int id : candidates) {
    const double d = distance_to_tour(instance, instance[id], order, points);
    if (d > best_distance) best_distance = d, best = id;
  }
  return best;
}

bool touches_all(const Instance& instance, std::span<const int> candidates,
                 std::span<const int> order, std::span<const Point> points, double tolerance,
                 int& start) {
  const int count = static_cast<int>(candidates.size());
  if (count == 0) return true;
  start = std::clamp(start, 0, count - 1);
  for (int s = 0; s < count; ++s) {
    const int i = (start + s) % count;
    if (distance_to_tour(instance, instance[candidates[i]], order, points) > tolerance) {
      start = i;
      return false;
    }
  }
  return true;
}

}  // namespace tspcn::exact
