// A target the routes must touch (a convex shape), or one of the route's own points: the depot,
// a fixed start or end, or the free-end node of an open path (see route.hpp).
#pragma once

#include <memory>

#include "tspcn/shape.hpp"

namespace tspcn {

class Target {
 public:
  enum class Role {
    kStop,   ///< a target to visit
    kDepot,  ///< where a closed route starts and ends (a point, target 0)
    kStart,  ///< where an open route starts (a point, target 0)
    kEnd,    ///< where an open route ends (a point, the last target before F)
    kFree,   ///< the free-end node of an open path (the last target; made by Instance)
  };

  Target(ShapePtr shape, Role role = Role::kStop) : role(role), shape_(std::move(shape)) {}
  /// A disk (z = 0) or ball of radius r (0: a point).
  static Target disk(Point center, double radius);
  static Target depot(Point at);
  static Target start(Point at);
  static Target end(Point at);

  /// A target to visit (not one of the route's own points).
  bool is_stop() const { return role == Role::kStop; }

  const Shape& shape() const { return *shape_; }
  const ShapePtr& shape_ptr() const { return shape_; }

  /// A point strictly inside (see Shape::anchor).
  Point anchor() const { return shape_->anchor(); }
  /// Upper bound on the distance from anchor() to the shape's points.
  double reach() const { return shape_->reach(); }
  double distance_to(Point p) const { return shape_->distance_to(p); }
  bool contains(Point p, double tolerance = 0.0) const { return shape_->contains(p, tolerance); }

  Role role = Role::kStop;

 private:
  ShapePtr shape_;
};

/// A lower bound on the distance between two sets from points inside them and upper bounds on
/// their points' distances from those (0 for a point): 0 when they may overlap.
inline double gap_between(Point a, double reach_a, Point b, double reach_b) {
  const double d = distance(a, b) - reach_a - reach_b;
  return d > 0.0 ? d : 0.0;
}

/// A lower bound on the distance between two targets from their anchors and reaches (exact for
/// disks and balls; 0 when they may overlap).
inline double gap_between(const Target& a, const Target& b) {
  return gap_between(a.anchor(), a.reach(), b.anchor(), b.reach());
}

}  // namespace tspcn
