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

double detour_past_ball(Point a, Point b, Point c, double r) {
  const double d = distance(closest_on_segment(a, b, c), c) - r;
  if (d <= 0.0) return 0.0;
  const double l = distance(a, b), s = std::sqrt(l * l + 4.0 * d * d) + l;
  return 4.0 * d * d / s - 1e-12 * s;
}

}  // namespace tspcn::geometry
