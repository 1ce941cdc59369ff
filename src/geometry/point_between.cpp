#include "geometry/point_between.hpp"

#include <algorithm>
#include <cmath>

namespace tspcn::geometry {

Point closest_on_segment(Point a, Point b, Point q) {
  const Point ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0) return a;
  const double t = std::clamp(dot(q - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace tspcn::geometry
