#include "exact/coverage.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::exact {

double distance_to_tour(const Target& target, std::span<const Point> points) {
  const std::size_t m = points.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    const Point a = points[k], b = points[k + 1 == m ? 0 : k + 1];
    best = std::min(best, target.shape().distance_to_segment(a, b));
    if (best == 0.0) break;
  }
  return best;
}

int farthest_untouched(const Instance& instance, std::span<const int> candidates,
                       std::span<const Point> points, double tolerance) {
  int best = -1;
  double best_distance = tolerance;
  for (int id : candidates) {
    const double d = distance_to_tour(instance[id], points);
    if (d > best_distance) best_distance = d, best = id;
  }
  return best;
}

bool touches_all(const Instance& instance, std::span<const int> candidates,
                 std::span<const Point> points, double tolerance, int& start) {
  const int count = static_cast<int>(candidates.size());
  if (count == 0) return true;
  start = std::clamp(start, 0, count - 1);
  for (int s = 0; s < count; ++s) {
    const int i = (start + s) % count;
    if (distance_to_tour(instance[candidates[i]], points) > tolerance) {
      start = i;
      return false;
    }
  }
  return true;
}

}  // namespace tspcn::exact
