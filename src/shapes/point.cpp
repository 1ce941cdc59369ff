// A point target (and the depot).
#include <cmath>

#include "shapes/registry.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::shapes {
namespace {

class PointShape final : public Shape {
 public:
  explicit PointShape(Point at) : p_(at) {}

  std::string type() const override { return "point"; }
  int dimension() const override { return 0; }
  Point anchor() const override { return p_; }
  double reach() const override { return 0.0; }
  double size() const override { return 0.0; }
  Box bounds() const override { return {p_, p_}; }
  Point project(Point) const override { return p_; }
  double distance_to(Point p) const override { return distance(p, p_); }
  double depth(Point p) const override { return -distance(p, p_); }
  SupportValue support(Point u, Point origin) const override {
    const Point c = p_ - origin;
    return {c.x * u.x + c.y * u.y + c.z * u.z,
            std::abs(c.x * u.x) + std::abs(c.y * u.y) + std::abs(c.z * u.z)};
  }
  Point support_point(Point) const override { return p_; }
  void constraints(std::vector<Constraint>&) const override {}
  Detour best_point_between(Point a, Point b) const override {
    const double cost = distance(a, p_) + distance(p_, b) - distance(a, b);
    return {p_, cost > 0.0 ? cost : 0.0};
  }
  bool contains_shape(const Shape& other) const override {
    return other.reach() == 0.0 && other.anchor() == p_;
  }
  bool same_as(const Shape& other) const override { return contains_shape(other); }
  ShapePtr section_at(double z) const override {
    if (p_.z != z) throw InputError("the plane z = " + std::to_string(z) + " misses a point");
    return std::make_shared<PointShape>(Point{p_.x, p_.y, 0.0});
  }

 private:
  Point p_;
};

}  // namespace

ShapePtr point(Point at) {
  if (!std::isfinite(at.x) || !std::isfinite(at.y) || !std::isfinite(at.z))
    throw InputError("a non-finite coordinate");
  return std::make_shared<PointShape>(at);
}

ShapePtr point_from_json(const ShapeJson& j) {
  const Point p = j.point("at", 0);
  return point(p);
}

}  // namespace tspcn::shapes
