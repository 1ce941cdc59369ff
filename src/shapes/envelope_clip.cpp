// A shape cut by the 3D working envelope z_min <= z <= z_max (the robot's reachable heights).
#include <algorithm>
#include <cmath>
#include <limits>

#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::shapes {
namespace {

class EnvelopeClip final : public Shape {
 public:
  EnvelopeClip(ShapePtr base, double z_min, double z_max, Point anchor)
      : base_(std::move(base)), lo_(z_min), hi_(z_max), anchor_(anchor) {}

  std::string type() const override { return base_->type(); }
  int dimension() const override { return base_->dimension(); }
  Point anchor() const override { return anchor_; }
  double reach() const override { return base_->reach() + distance(anchor_, base_->anchor()); }
  double size() const override { return base_->size(); }
  Box bounds() const override {
    Box b = base_->bounds();
    b.lo.z = std::max(b.lo.z, lo_), b.hi.z = std::min(b.hi.z, hi_);
    return b;
  }
  Point clamp(Point p) const { return {p.x, p.y, std::clamp(p.z, lo_, hi_)}; }
  // When the base's nearest point leaves the envelope, the nearest point lies on the plane it
  // crosses, z = c, and is P_base(p + lambda e_z) for the multiplier lambda of that plane; the
  // height of P_base(p + lambda e_z) grows with lambda, so lambda is found by bisection.
  Point project(Point p) const override {
    const Point first = base_->project(p);
    if (first.z >= lo_ && first.z <= hi_) return first;
    const bool above = first.z > hi_;
    const double c = above ? hi_ : lo_;
    auto at = [&](double lambda) { return base_->project({p.x, p.y, p.z + lambda}); };
    double step = std::abs(p.z - c) + base_->size() + 1.0;
    double inside = 0.0, outside = 0.0;  // multipliers on either side of z = c
    for (int i = 0; i < 80; ++i, step *= 2.0) {
      inside = above ? -step : step;
      const double z = at(inside).z;
      if (above ? z <= c : z >= c) break;
      outside = inside;
    }
    for (int i = 0; i < 200 && inside != outside; ++i) {
      const double mid = 0.5 * (inside + outside);
      if (mid == inside || mid == outside) break;
      const double z = at(mid).z;
      if (above ? z <= c : z >= c)
        inside = mid;
      else
        outside = mid;
    }
    return clamp(at(inside));
  }
  double depth(Point p) const override {
    const double d = std::min({base_->depth(p), p.z - lo_, hi_ - p.z});
    return d > 0.0 ? d : -distance_to(p);
  }
  // h(u) <= h_base(u - b e_z) + h_slab(b e_z) for every b: the least over b (convex in b) by
  // golden-section search; the bound stays valid wherever the search ends.
  SupportValue support(Point u, Point origin) const override {
    const double n = norm(u) + std::numeric_limits<double>::denorm_min();
    const double b_lo = std::isfinite(lo_) ? -8.0 * n : 0.0;
    const double b_hi = std::isfinite(hi_) ? 8.0 * n : 0.0;
    auto split = [&](double b) {
      SupportValue s = base_->support({u.x, u.y, u.z - b}, origin);
      if (b != 0.0) {
        const double z = (b > 0.0 ? hi_ : lo_) - origin.z;
        s.value += b * z;
        s.magnitude += std::abs(b * z) + std::abs(b) * std::abs(origin.z);
      }
      return s;
    };
    constexpr double kRatio = 0.6180339887498949;
    double a = b_lo, c = b_hi;
    double x1 = c - kRatio * (c - a), x2 = a + kRatio * (c - a);
    double f1 = split(x1).value, f2 = split(x2).value;
    for (int it = 0; it < 80 && c - a > 0.0; ++it) {
      if (f1 <= f2) {
        c = x2, x2 = x1, f2 = f1, x1 = c - kRatio * (c - a), f1 = split(x1).value;
      } else {
        a = x1, x1 = x2, f1 = f2, x2 = a + kRatio * (c - a), f2 = split(x2).value;
      }
    }
    SupportValue best = split(f1 <= f2 ? x1 : x2);
    const SupportValue at_zero = split(0.0);
    if (at_zero.value < best.value) best = at_zero;
    return best;
  }
  Point support_point(Point u) const override { return project(base_->support_point(u)); }
  // The clipped set lies inside the base and inside the ball around its own anchor.
  double detour_at_least(Point a, Point b) const override {
    return std::max(base_->detour_at_least(a, b), Shape::detour_at_least(a, b));
  }
  void constraints(std::vector<Constraint>& out) const override {
    const std::size_t first = out.size();
    base_->constraints(out);
    const Point shift = anchor_ - base_->anchor();  // the base's terms, moved to this anchor
    for (std::size_t i = first; i < out.size(); ++i) {
      if (out[i].kind == Constraint::kHalfSpace)
        out[i].r -= dot(out[i].a, shift);
      else
        out[i].c = out[i].c - shift;
    }
    if (std::isfinite(hi_)) out.push_back({Constraint::kHalfSpace, {}, {0, 0, 1}, hi_ - anchor_.z});
    if (std::isfinite(lo_))
      out.push_back({Constraint::kHalfSpace, {}, {0, 0, -1}, anchor_.z - lo_});
  }
  std::vector<Point> key_points() const override { return base_->key_points(); }
  bool contains_shape(const Shape& other) const override {
    if (const auto* o = dynamic_cast<const EnvelopeClip*>(&other))
      if (o->lo_ == lo_ && o->hi_ == hi_) return base_->contains_shape(*o->base_);
    return Shape::contains_shape(other);
  }
  bool same_as(const Shape& other) const override {
    const auto* o = dynamic_cast<const EnvelopeClip*>(&other);
    return o && o->lo_ == lo_ && o->hi_ == hi_ && base_->same_as(*o->base_);
  }

 private:
  ShapePtr base_;
  double lo_, hi_;
  Point anchor_;
};

}  // namespace

// The anchor: a point of the base at a height strictly inside both the base's and the
// envelope's range of heights, moved a little towards the base's own anchor.
ShapePtr clip_to_envelope(ShapePtr shape, double z_min, double z_max, const std::string& where) {
  if (std::isnan(z_min) || std::isnan(z_max) || z_min > z_max)
    throw InputError(where + "the envelope is empty");
  const Point top = shape->support_point({0, 0, 1}), bottom = shape->support_point({0, 0, -1});
  if (bottom.z >= z_min && top.z <= z_max) return shape;  // wholly inside: nothing to cut
  const double lo = std::max(bottom.z, z_min), hi = std::min(top.z, z_max);
  if (!(lo < hi)) throw InputError(where + "the target lies outside the envelope");
  const double level = 0.5 * (lo + hi);
  const double t = top.z > bottom.z ? (level - bottom.z) / (top.z - bottom.z) : 0.5;
  const Point on_segment = bottom + t * (top - bottom);
  const Point inner = shape->anchor();
  // Mixing with the interior anchor makes the point strictly inside the base; a small enough
  // weight keeps its height strictly inside (lo, hi).
  double w = 0.5;
  Point anchor = on_segment;
  for (int i = 0; i < 60; ++i, w *= 0.5) {
    anchor = (1.0 - w) * on_segment + w * inner;
    if (anchor.z > lo && anchor.z < hi && shape->depth(anchor) > 0.0) break;
  }
  if (!(anchor.z > lo && anchor.z < hi && shape->depth(anchor) > 0.0))
    throw InputError(where + "the target meets the envelope in too thin a slice");
  return std::make_shared<EnvelopeClip>(std::move(shape), z_min, z_max, anchor);
}

}  // namespace tspcn::shapes
