#include "tspcn/tour.hpp"

namespace tspcn {

double closed_length(std::span<const Point> points) {
  const std::size_t m = points.size();
  if (m < 2) return 0.0;
  double total = 0.0;
  for (std::size_t k = 0; k < m; ++k) total += distance(points[k], points[k + 1 == m ? 0 : k + 1]);
  return total;
}

double path_length(std::span<const Point> points) {
  double total = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) total += distance(points[k - 1], points[k]);
  return total;
}

}  // namespace tspcn
