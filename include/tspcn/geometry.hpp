// Points and targets: the geometry every part of tspcn shares.
#pragma once

#include <cmath>

namespace tspcn {

/// A point in the plane or in space (z is 0 for planar instances).
struct Point {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Point operator*(double s, Point a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(const Point&, const Point&) = default;
};

inline double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(Point a) {
  return std::sqrt(dot(a, a));
}
inline double distance(Point a, Point b) {
  return norm(a - b);
}

}  // namespace tspcn
