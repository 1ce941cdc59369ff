// Convex polygon in the plane: the intersection of its edges' half-planes.
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/point_between.hpp"
#include "shapes/registry.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::shapes {
namespace {

double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}

class Polygon final : public Shape {
 public:
  // vertices: counter-clockwise, convex, z = 0.
  explicit Polygon(std::vector<Point> vertices) : v_(std::move(vertices)) {
    const std::size_t m = v_.size();
    for (Point p : v_) centroid_ = centroid_ + (1.0 / static_cast<double>(m)) * p;
    for (std::size_t i = 0; i < m; ++i) {
      const Point e = v_[(i + 1) % m] - v_[i];
      const Point outward{e.y, -e.x, 0.0};
      normals_.push_back((1.0 / norm(outward)) * outward);
      reach_ = std::max(reach_, distance(v_[i], centroid_));
      for (Point q : v_) diameter_ = std::max(diameter_, distance(v_[i], q));
    }
  }

  std::string type() const override { return "polygon"; }
  int dimension() const override { return 2; }
  Point anchor() const override { return centroid_; }
  double reach() const override { return reach_; }
  double size() const override { return diameter_; }
  Box bounds() const override {
    Box b{v_.front(), v_.front()};
    for (Point p : v_)
      b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), 0.0},
      b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), 0.0};
    return b;
  }
  bool inside(Point p) const {
    for (std::size_t i = 0; i < v_.size(); ++i)
      if (dot(p - v_[i], normals_[i]) > 0.0) return false;
    return p.z == 0.0;
  }
  Point project(Point p) const override {
    const Point flat{p.x, p.y, 0.0};
    if (inside(flat)) return flat;
    Point best = v_.front();
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v_.size(); ++i) {
      const Point q = geometry::closest_on_segment(v_[i], v_[(i + 1) % v_.size()], flat);
      const double d = distance(q, flat);
      if (d < best_d) best_d = d, best = q;
    }
    return best;
  }
  double depth(Point p) const override {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v_.size(); ++i) d = std::min(d, -dot(p - v_[i], normals_[i]));
    return d > 0.0 && p.z == 0.0 ? d : -distance_to(p);
  }
  SupportValue support(Point u, Point origin) const override {
    SupportValue best{-std::numeric_limits<double>::infinity(), 0.0};
    for (Point v : v_) {
      const Point c = v - origin;
      const double value = c.x * u.x + c.y * u.y + c.z * u.z;
      best.value = std::max(best.value, value);
      best.magnitude = std::max(best.magnitude, std::abs(c.x * u.x) + std::abs(c.y * u.y));
    }
    return best;
  }
  Point support_point(Point u) const override {
    Point best = v_.front();
    for (Point v : v_)
      if (dot(v, u) > dot(best, u)) best = v;
    return best;
  }
  void constraints(std::vector<Constraint>& out) const override {
    for (std::size_t i = 0; i < v_.size(); ++i)
      out.push_back({Constraint::kHalfSpace, {}, normals_[i], dot(v_[i] - centroid_, normals_[i])});
  }
  // Outside the polygon the best detour point lies on an edge: each edge is a convex 1D problem.
  Detour best_point_between(Point a, Point b) const override {
    if (distance_to_segment(a, b) == 0.0) {
      const Point q = closest_on_segment_to(a, b);
      return {q, 0.0};
    }
    Detour best{v_.front(), std::numeric_limits<double>::infinity()};
    const double ab = distance(a, b);
    for (std::size_t i = 0; i < v_.size(); ++i) {
      const Point p0 = v_[i], p1 = v_[(i + 1) % v_.size()];
      auto f = [&](double t) {
        const Point p = p0 + t * (p1 - p0);
        return distance(a, p) + distance(p, b);
      };
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
        const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
        if (f(m1) <= f(m2))
          hi = m2;
        else
          lo = m1;
      }
      const double t = 0.5 * (lo + hi);
      const double cost = f(t) - ab;
      if (cost < best.cost) best = {p0 + t * (p1 - p0), std::max(cost, 0.0)};
    }
    return best;
  }
  double distance_to_segment(Point a, Point b) const override {
    if (inside(a) || inside(b)) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v_.size(); ++i) {
      const Point p0 = v_[i], p1 = v_[(i + 1) % v_.size()];
      const double s1 = cross(p1 - p0, a - p0), s2 = cross(p1 - p0, b - p0);
      const double s3 = cross(b - a, p0 - a), s4 = cross(b - a, p1 - a);
      if (a.z == 0.0 && b.z == 0.0 && s1 * s2 <= 0.0 && s3 * s4 <= 0.0) return 0.0;
      d = std::min({d, distance(a, geometry::closest_on_segment(p0, p1, a)),
                    distance(b, geometry::closest_on_segment(p0, p1, b)),
                    distance(p0, geometry::closest_on_segment(a, b, p0))});
    }
    return d;
  }
  bool same_as(const Shape& other) const override {
    const auto* o = dynamic_cast<const Polygon*>(&other);
    return o && o->v_ == v_;
  }
  std::vector<Point> vertices() const override { return v_; }
  ShapePtr section_at(double z) const override {
    if (z != 0.0) throw InputError("the plane z = " + std::to_string(z) + " misses a polygon");
    return std::make_shared<Polygon>(v_);
  }

 private:
  std::vector<Point> v_, normals_;
  Point centroid_;
  double reach_ = 0.0, diameter_ = 0.0;
};

}  // namespace

ShapePtr polygon(std::vector<Point> vertices, const std::string& where) {
  const std::size_t m = vertices.size();
  if (m < 3) throw InputError(where + "a polygon needs at least 3 vertices");
  for (Point& p : vertices) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(where + "a non-finite vertex");
    p.z = 0.0;
  }
  double area = 0.0;
  for (std::size_t i = 0; i < m; ++i) area += cross(vertices[i], vertices[(i + 1) % m]);
  if (area < 0.0) std::reverse(vertices.begin(), vertices.end());
  double scale = 0.0;
  for (Point p : vertices) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  if (!(std::abs(area) > 1e-24 * scale * scale))
    throw InputError(where + "the polygon has no area");
  // Convex: every other vertex strictly left of each edge (no collinear vertices, one turn).
  for (std::size_t i = 0; i < m; ++i) {
    const Point a = vertices[i], b = vertices[(i + 1) % m];
    for (std::size_t k = 2; k < m; ++k)
      if (cross(b - a, vertices[(i + k) % m] - a) <= 0.0)
        throw InputError(where + "the polygon is not strictly convex (edge " + std::to_string(i) +
                         ")");
  }
  return std::make_shared<Polygon>(std::move(vertices));
}

ShapePtr polygon_from_json(const ShapeJson& j) {
  return polygon(j.points("vertices", 2), j.where());
}

}  // namespace tspcn::shapes
