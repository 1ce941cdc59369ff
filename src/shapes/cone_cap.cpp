// Cone cap: {p : |p - apex| <= range, angle(p - apex, axis) <= half_angle}, a second-order cone
// cut by a ball around its apex: the positions from which a laser or sensor reaches the apex.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "shapes/registry.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::shapes {
namespace {

class ConeCap final : public Shape {
 public:
  ConeCap(Point apex, Point unit_axis, double half_angle, double range)
      : a_(apex), e_(unit_axis), alpha_(half_angle), range_(range) {
    cos_ = std::cos(alpha_), sin_ = std::sin(alpha_);
  }

  std::string type() const override { return "cone"; }
  int dimension() const override { return 3; }
  Point anchor() const override { return a_ + (0.5 * range_) * e_; }
  // From the anchor the farthest points are the rim (or the apex and the top, at range / 2).
  double reach() const override { return range_ * std::max(0.5, std::sqrt(1.25 - cos_)); }
  double size() const override { return range_; }
  Box bounds() const override {
    Box b;
    b.lo = {support_point({-1, 0, 0}).x, support_point({0, -1, 0}).y, support_point({0, 0, -1}).z};
    b.hi = {support_point({1, 0, 0}).x, support_point({0, 1, 0}).y, support_point({0, 0, 1}).z};
    return b;
  }
  // Projection onto the cone, then onto the ball around its apex (exact for a ball centred at
  // the cone's apex).
  Point project(Point p) const override {
    const Point x = p - a_;
    const double s = dot(x, e_);
    const Point perp = x - s * e_;
    const double rho = norm(perp);
    Point q;
    if (rho <= s * sin_ / cos_) {
      q = x;
    } else if (s * cos_ <= -rho * sin_) {  // the polar cone: the apex is nearest
      q = Point{};
    } else {
      const Point d = cos_ * e_ + (sin_ / rho) * perp;  // the generator nearest to x
      q = dot(x, d) * d;
    }
    const double n = norm(q);
    if (n > range_) q = (range_ / n) * q;
    return a_ + q;
  }
  double depth(Point p) const override {
    const Point x = p - a_;
    const double s = dot(x, e_);
    const double rho = norm(x - s * e_);
    const double inside = std::min(range_ - norm(x), s * sin_ - rho * cos_);
    return inside > 0.0 ? inside : -distance_to(p);
  }
  // theta = angle(u, axis): within alpha the top of the ball, beyond alpha + 90 degrees the apex,
  // between them the rim generator nearest to u.
  SupportValue support(Point u, Point origin) const override {
    const Point c = a_ - origin;
    const double base = c.x * u.x + c.y * u.y + c.z * u.z;
    const double mag = std::abs(c.x * u.x) + std::abs(c.y * u.y) + std::abs(c.z * u.z);
    const double n = norm(u);
    if (n == 0.0) return {base, mag};
    const double along = dot(u, e_);
    const double across = norm(u - along * e_);
    // |u| cos(theta - alpha) = along cos + across sin
    const double rim = along * cos_ + across * sin_;
    const double extra = along >= n * cos_ ? range_ * n : (rim > 0.0 ? range_ * rim : 0.0);
    // The trigonometry and the projection add a few more roundings of range |u|.
    return {base + extra, mag + 4.0 * range_ * n};
  }
  Point support_point(Point u) const override {
    const double n = norm(u);
    if (n == 0.0) return anchor();
    const double along = dot(u, e_);
    const Point perp = u - along * e_;
    const double across = norm(perp);
    if (along >= n * cos_) return a_ + (range_ / n) * u;
    if (along * cos_ + across * sin_ <= 0.0) return a_;
    const Point d = across > 0.0 ? cos_ * e_ + (sin_ / across) * perp : e_;
    return a_ + range_ * d;
  }
  void constraints(std::vector<Constraint>& out) const override {
    const Point apex = a_ - anchor();
    out.push_back({Constraint::kBall, apex, {}, range_});
    out.push_back({Constraint::kCone, apex, e_, 1.0 / (cos_ * cos_)});
  }
  std::vector<Point> key_points() const override { return {a_}; }
  bool same_as(const Shape& other) const override {
    const auto* o = dynamic_cast<const ConeCap*>(&other);
    return o && o->a_ == a_ && o->e_ == e_ && o->alpha_ == alpha_ && o->range_ == range_;
  }
  // With a vertical axis the plane z cuts a disk: the cone's (radius h tan) and the ball's.
  ShapePtr section_at(double z) const override {
    if (e_.x != 0.0 || e_.y != 0.0) return nullptr;
    const double h = (z - a_.z) * e_.z;
    if (h <= 0.0 || h >= range_)
      throw InputError("the plane z = " + std::to_string(z) + " misses a cone");
    const double r = std::min(h * sin_ / cos_, std::sqrt(range_ * range_ - h * h));
    return disk({a_.x, a_.y, 0.0}, r);
  }

 private:
  Point a_, e_;
  double alpha_, range_, cos_, sin_;
};

}  // namespace

ShapePtr cone_cap(Point apex, Point axis, double half_angle_degrees, double range,
                  const std::string& where) {
  for (double v : {apex.x, apex.y, apex.z, axis.x, axis.y, axis.z, half_angle_degrees, range})
    if (!std::isfinite(v)) throw InputError(where + "a non-finite number");
  const double n = norm(axis);
  if (!(n > 0.0)) throw InputError(where + "the cone's axis has length 0");
  if (!(half_angle_degrees > 0.0 && half_angle_degrees < 90.0))
    throw InputError(where + "half_angle must lie in (0, 90) degrees");
  if (!(range > 0.0)) throw InputError(where + "range must be > 0");
  return std::make_shared<ConeCap>(apex, (1.0 / n) * axis,
                                   half_angle_degrees * std::numbers::pi / 180.0, range);
}

ShapePtr cone_cap_from_json(const ShapeJson& j) {
  return cone_cap(j.point("apex", 3), j.point("axis", 3), j.number("half_angle"), j.number("range"),
                  j.where());
}

}  // namespace tspcn::shapes
