// Disk (2D) and ball (3D): {p : |p - center| <= radius}.
#include <algorithm>
#include <cmath>

#include "geometry/point_between.hpp"
#include "shapes/registry.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::shapes {
namespace {

class Ball final : public Shape {
 public:
  Ball(Point center, double radius, bool planar) : c_(center), r_(radius), planar_(planar) {}

  std::string type() const override { return planar_ ? "disk" : "ball"; }
  int dimension() const override { return planar_ ? 2 : 3; }
  Point anchor() const override { return c_; }
  double reach() const override { return r_; }
  double size() const override { return r_; }
  Box bounds() const override {
    const double rz = planar_ ? 0.0 : r_;
    return {{c_.x - r_, c_.y - r_, c_.z - rz}, {c_.x + r_, c_.y + r_, c_.z + rz}};
  }
  Point project(Point p) const override {
    const double off = distance(p, c_);
    return off <= r_ ? p : c_ + (r_ / off) * (p - c_);
  }
  double distance_to(Point p) const override {
    const double d = distance(p, c_) - r_;
    return d > 0.0 ? d : 0.0;
  }
  double depth(Point p) const override { return r_ - distance(p, c_); }
  bool deep_inside(Point p, double fraction) const override {
    return distance(p, c_) < r_ * (1.0 - fraction);
  }
  SupportValue support(Point u, Point origin) const override {
    const Point c = c_ - origin;
    const double ru = r_ * norm(u);
    return {(c.x * u.x + c.y * u.y + c.z * u.z) + ru,
            std::abs(c.x * u.x) + std::abs(c.y * u.y) + std::abs(c.z * u.z) + ru};
  }
  Point support_point(Point u) const override {
    const double n = norm(u);
    return n > 0.0 ? c_ + (r_ / n) * u : c_;
  }
  void constraints(std::vector<Constraint>& out) const override {
    out.push_back({Constraint::kBall, {}, {}, r_});
  }
  Detour best_point_between(Point a, Point b) const override;
  double detour_at_least(Point a, Point b) const override {
    return geometry::detour_past_ball(a, b, c_, r_);
  }
  double distance_to_segment(Point a, Point b) const override {
    return distance_to(geometry::closest_on_segment(a, b, c_));
  }
  Point closest_on_segment_to(Point a, Point b) const override {
    return geometry::closest_on_segment(a, b, c_);
  }
  bool near_segment(const Segment& segment, double enough) const override {
    const Point ac = c_ - segment.a;
    const double t = std::clamp(dot(ac, segment.ab) * segment.inverse_length2, 0.0, 1.0);
    const Point d = ac - t * segment.ab;
    const double reach = r_ + enough;
    return dot(d, d) <= reach * reach;
  }
  bool contains_shape(const Shape& other) const override {
    Point c;
    double r;
    if (!other.as_circle(c, r)) return Shape::contains_shape(other);
    const double margin = 1e-12 * (1.0 + r_);
    return distance(c_, c) + r + margin <= r_;
  }
  bool same_as(const Shape& other) const override {
    Point c;
    double r;
    return other.as_circle(c, r) && c == c_ && r == r_;
  }
  ShapePtr section_at(double z) const override {
    if (planar_) return nullptr;
    const double h = z - c_.z, q = r_ * r_ - h * h;
    if (q < 0.0) throw InputError("the plane z = " + std::to_string(z) + " misses a ball");
    return std::make_shared<Ball>(Point{c_.x, c_.y, 0.0}, std::sqrt(q), true);
  }
  bool as_circle(Point& center, double& radius) const override {
    center = c_, radius = r_;
    return true;
  }

 private:
  Point c_;
  double r_;
  bool planar_;
};

// Both a and b outside the disk: the optimum lies on the boundary, in the plane through a, b and
// the center, on the arc between the directions to a and b; found in that plane's 2D frame.
Detour Ball::best_point_between(Point a, Point b) const {
  const Point c = c_;
  const double r = r_;
  const double ab = distance(a, b);
  const Point q = geometry::closest_on_segment(a, b, c);
  if (distance(q, c) <= r) return {q, 0.0};
  if (r == 0.0) return {c, std::max(distance(a, c) + distance(c, b) - ab, 0.0)};
  const Point ua = a - c;
  const double la = norm(ua);
  const Point e1 = (1.0 / la) * ua;
  const Point ub = b - c;
  Point perp = ub - dot(ub, e1) * e1;
  // Where b - c is nearly parallel to a - c, the subtraction cancels and leaves a part along e1
  // that is large next to perp (a point between two nearly equal points left the disk by 2e-8 of
  // its radius): removed by a second pass.
  perp = perp - dot(perp, e1) * e1;
  const double lp = norm(perp);
  Point e2;
  // perp is rounding noise (not orthogonal to e1) when a, b and c are collinear to within
  // rounding, as when a = b: then the collinear case (found by the fleet search, whose empty and
  // one-stop routes put a target between two equal points).
  if (lp > 1e-12 * std::max(la, norm(ub))) {
    e2 = (1.0 / lp) * perp;
  } else {  // a, b, c collinear, c beyond one end of the segment: the point facing it
    const Point p = c + r * e1;
    return {p, std::max(distance(a, p) + distance(p, b) - ab, 0.0)};
  }
  const double bx = dot(ub, e1), by = dot(ub, e2);  // a is at (la, 0), b at (bx, by), by > 0
  const double theta_b = std::atan2(by, bx);        // in (0, pi)
  // f(t) = |A - r u(t)| + |B - r u(t)|; f'(0) < 0 < f'(theta_b). Safeguarded Newton on f'.
  auto derivs = [&](double t, double& f1, double& f2) {
    const double ct = std::cos(t), st = std::sin(t);
    const double px = r * ct, py = r * st;
    const double dax = px - la, day = py, dbx = px - bx, dby = py - by;
    const double na = std::hypot(dax, day), nb = std::hypot(dbx, dby);
    const double tx = -r * st, ty = r * ct;   // dp/dt
    const double sx = -r * ct, sy = -r * st;  // d2p/dt2
    const double ga = (dax * tx + day * ty) / na, gb = (dbx * tx + dby * ty) / nb;
    f1 = ga + gb;
    f2 = (tx * tx + ty * ty + dax * sx + day * sy - ga * ga) / na +
         (tx * tx + ty * ty + dbx * sx + dby * sy - gb * gb) / nb;
  };
  double lo = 0.0, hi = theta_b, t = 0.5 * theta_b;
  for (int it = 0; it < 100; ++it) {
    double f1, f2;
    derivs(t, f1, f2);
    if (f1 < 0.0)
      lo = t;
    else
      hi = t;
    double next = (f2 > 0.0) ? t - f1 / f2 : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 * (1.0 + std::abs(t)) || hi - lo <= 1e-15) {
      t = next;
      break;
    }
    t = next;
  }
  const Point p = c + (r * std::cos(t)) * e1 + (r * std::sin(t)) * e2;
  const double cost = distance(a, p) + distance(p, b) - ab;
  return {p, std::max(cost, 0.0)};
}

ShapePtr make(Point center, double radius, bool planar, const std::string& where) {
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z) ||
      !std::isfinite(radius))
    throw InputError(where + "a non-finite coordinate or radius");
  if (radius < 0.0) throw InputError(where + "a negative radius");
  if (planar) center.z = 0.0;
  return std::make_shared<Ball>(center, radius, planar);
}

}  // namespace

ShapePtr disk(Point center, double radius, const std::string& where) {
  return make(center, radius, true, where);
}
ShapePtr ball(Point center, double radius, const std::string& where) {
  return make(center, radius, false, where);
}

ShapePtr disk_from_json(const ShapeJson& j) {
  return make(j.point("center", 2), j.number("radius"), true, j.where());
}
ShapePtr ball_from_json(const ShapeJson& j) {
  return make(j.point("center", 3), j.number("radius"), false, j.where());
}

}  // namespace tspcn::shapes
