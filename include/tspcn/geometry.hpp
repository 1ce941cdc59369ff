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

/// A target the tour must touch: a disk (2D) or ball (3D) of radius >= 0. Radius 0 is a point.
/// The depot is a target of radius 0 flagged as such. Later shapes (cone caps) extend this type.
struct Target {
  Point center;
  double radius = 0.0;
  bool is_depot = false;

  /// Distance from p to the target (0 when p lies inside or on it).
  double distance_to(Point p) const {
    const double d = distance(p, center) - radius;
    return d > 0.0 ? d : 0.0;
  }
  bool contains(Point p, double tolerance = 0.0) const {
    return distance(p, center) <= radius + tolerance;
  }
};

/// Smallest distance between two targets (0 when they overlap).
inline double gap_between(const Target& a, const Target& b) {
  const double d = distance(a.center, b.center) - a.radius - b.radius;
  return d > 0.0 ? d : 0.0;
}

}  // namespace tspcn
