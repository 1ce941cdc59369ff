// A target the routes must touch: a convex shape, or the depot (a point).
#pragma once

#include <memory>

#include "tspcn/shape.hpp"

namespace tspcn {

class Target {
 public:
  Target(ShapePtr shape, bool is_depot = false) : is_depot(is_depot), shape_(std::move(shape)) {}
  /// A disk (z = 0) or ball of radius r (0: a point).
  static Target disk(Point center, double radius);
  static Target depot(Point at);

  const Shape& shape() const { return *shape_; }
  const ShapePtr& shape_ptr() const { return shape_; }

  /// A point strictly inside (see Shape::anchor).
  Point anchor() const { return shape_->anchor(); }
  /// Upper bound on the distance from anchor() to the shape's points.
  double reach() const { return shape_->reach(); }
  double distance_to(Point p) const { return shape_->distance_to(p); }
  bool contains(Point p, double tolerance = 0.0) const { return shape_->contains(p, tolerance); }

  /// The depot: where the tour starts and ends (a point, target 0), not a target to visit.
  bool is_depot = false;

 private:
  ShapePtr shape_;
};

/// A lower bound on the distance between two targets from their anchors and reaches (exact for
/// disks and balls; 0 when they may overlap).
inline double gap_between(const Target& a, const Target& b) {
  const double d = distance(a.anchor(), b.anchor()) - a.reach() - b.reach();
  return d > 0.0 ? d : 0.0;
}

}  // namespace tspcn
