// The shape interface: what every part of tspcn may ask of a target's convex set.
//
// Disk, ball, point, cone cap and convex polygon (and a shape cut by the working envelope) live
// behind this interface in src/shapes/, one file each; the rest of the code sees only this
// header and the factories in tspcn/shapes.hpp. docs/formats.md says how to add a shape.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn {

/// One primitive constraint of a shape, written relative to the shape's anchor (y = p - anchor):
/// the shape is the intersection of its constraints, each of the form g(y) > 0 inside.
///  - kBall:      g = r^2 - |y - c|^2
///  - kHalfSpace: g = r - a . y          (a: the outward normal, any length)
///  - kCone:      g = (a . x)^2 / cos^2 - |x|^2 with x = y - c, on the side a . x > 0
///                (a: the unit axis, r = 1 / cos^2 of the half-angle)
/// The fixed-order optimizer's barrier is -sum log g over them.
struct Constraint {
  enum Kind : unsigned char { kBall, kHalfSpace, kCone };
  Kind kind = kBall;
  Point c;
  Point a;
  double r = 0.0;
};

/// The value of a support function with a bound on the magnitudes it was computed from (its
/// rounding error is a few machine epsilons of `magnitude`).
struct SupportValue {
  double value = 0.0;
  double magnitude = 0.0;
};

struct Box {
  Point lo, hi;
};

/// The best point of a shape for a detour between two points.
struct Detour {
  Point point;  ///< the point of the shape minimising |a - p| + |p - b|
  double cost;  ///< |a - p| + |p - b| - |a - b| (>= 0; 0 when segment ab meets the shape)
};

/// A segment from a to a + ab with 1 / |ab|^2 (0 where ab is zero), made once for the many
/// shapes that a scan tests against it.
struct Segment {
  Point a, ab;
  double inverse_length2 = 0.0;
  static Segment between(Point a, Point b) {
    const Point ab = b - a;
    const double len2 = dot(ab, ab);
    return {a, ab, len2 > 0.0 ? 1.0 / len2 : 0.0};
  }
};

/// A closed convex set, immutable. Points are 3D; planar shapes keep z = 0.
class Shape {
 public:
  virtual ~Shape();

  /// The type name of the problem JSON ("disk", "ball", "point", "cone", "polygon").
  virtual std::string type() const = 0;
  /// 2 or 3 where the shape exists only in that dimension, 0 for either (ball/disk, point).
  virtual int dimension() const = 0;
  /// A point strictly inside the shape (the point itself for a point): the search's stand-in for
  /// the target before its point is chosen.
  virtual Point anchor() const = 0;
  /// An upper bound on |p - anchor()| over the shape (the radius for a disk; 0 for a point).
  virtual double reach() const = 0;
  /// The size that scales the checker's tolerance: the radius, the cone's range, the polygon's
  /// diameter.
  virtual double size() const = 0;
  virtual Box bounds() const = 0;

  /// The point of the shape nearest to p.
  virtual Point project(Point p) const = 0;
  /// Distance from p to the shape (0 inside).
  virtual double distance_to(Point p) const { return distance(p, project(p)); }
  /// How deep p lies inside: the distance to the boundary for a point inside, <= 0 outside.
  virtual double depth(Point p) const = 0;
  bool contains(Point p, double tolerance = 0.0) const { return distance_to(p) <= tolerance; }
  /// Whether p lies inside, deeper than `fraction` of size() from the boundary.
  virtual bool deep_inside(Point p, double fraction) const { return depth(p) > fraction * size(); }

  /// h(u) = max over the shape of u . (p - origin).
  virtual SupportValue support(Point u, Point origin) const = 0;
  /// A point of the shape where u . p is largest.
  virtual Point support_point(Point u) const = 0;

  /// The barrier's constraints (see Constraint); none for a point.
  virtual void constraints(std::vector<Constraint>& out) const = 0;

  /// Minimises |a - p| + |p - b| over the shape. The default solves the convex problem with the
  /// shape's barrier (each thread remembering its last few thousand answers); shapes with a
  /// closed form override it.
  virtual Detour best_point_between(Point a, Point b) const;
  /// A lower bound on best_point_between(a, b).cost, cheap to compute: searches skip the exact
  /// detour where this bound already rules it out. The default is the bound for the ball of
  /// radius reach() around anchor(), which holds the shape.
  virtual double detour_at_least(Point a, Point b) const;
  /// Distance from the segment ab to the shape (0 when they meet).
  virtual double distance_to_segment(Point a, Point b) const;
  /// The point of the segment ab closest to the shape.
  virtual Point closest_on_segment_to(Point a, Point b) const;
  /// Whether distance_to_segment of the segment is at most `enough` (>= 0), up to rounding;
  /// shapes with a closed form answer without a square root or a division.
  virtual bool near_segment(const Segment& segment, double enough) const {
    return distance_to_segment(segment.a, segment.a + segment.ab) <= enough;
  }

  /// Whether every point of `other` lies inside this shape with room for rounding (false when
  /// not sure: the caller only loses a presolve).
  virtual bool contains_shape(const Shape& other) const;
  /// The same set given by the same data.
  virtual bool same_as(const Shape& other) const = 0;
  /// Points a picture marks (a cone's apex: the spot it reaches); none for most shapes.
  virtual std::vector<Point> key_points() const { return {}; }
  /// The polygon's vertices; empty for curved shapes.
  virtual std::vector<Point> vertices() const { return {}; }
  /// The planar set of the shape's points at height z (z = 0 after), for a problem held in one
  /// plane; null where this shape cannot say. Throws InputError when the plane misses it.
  virtual std::shared_ptr<const Shape> section_at(double z) const {
    (void)z;
    return nullptr;
  }
  /// Center and radius when the shape is a disk or ball (the paper's circle models need them).
  virtual bool as_circle(Point& center, double& radius) const {
    (void)center, (void)radius;
    return false;
  }

 protected:
  Shape();
  Shape(const Shape&);
  Shape& operator=(const Shape&) = delete;

 private:
  Detour barrier_point_between(Point a, Point b) const;

  /// Distinct for every shape made (a copy too): the key of the default best_point_between's
  /// memo, which a later shape at the same address must not read.
  std::uint64_t serial_;
};

using ShapePtr = std::shared_ptr<const Shape>;

}  // namespace tspcn
