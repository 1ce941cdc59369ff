// Every shape against sampled points of its set: support function, projection, detours, depth,
// barrier terms; and the fixed-order optimizer's certificate on each shape.
#include "tspcn/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>
#include <random>

#include "geometry/point_between.hpp"
#include "shapes/barrier_terms.hpp"
#include "test_support.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {
namespace {

struct Case {
  std::string name;
  ShapePtr shape;
  int dimension;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"disk", shapes::disk({1, 2, 0}, 3), 2});
  out.push_back({"ball", shapes::ball({1, 2, 3}, 2), 3});
  out.push_back(
      {"polygon", shapes::polygon({{0, 0, 0}, {4, -1, 0}, {6, 2, 0}, {3, 5, 0}, {-1, 3, 0}}), 2});
  out.push_back({"cone", shapes::cone_cap({1, 1, 0}, {0.3, -0.2, 1}, 35, 5), 3});
  out.push_back({"wide cone", shapes::cone_cap({0, 0, 0}, {1, 1, 0.2}, 75, 3), 3});
  out.push_back({"clipped cone",
                 shapes::clip_to_envelope(shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 30, 10), 4, 7),
                 3});
  out.push_back(
      {"clipped tilted cone",
       shapes::clip_to_envelope(shapes::cone_cap({0, 0, 0}, {1, 0, 2}, 40, 10), -1e300, 5), 3});
  return out;
}

// Points of the shape: rejection sampling in its bounding box, plus its support points.
std::vector<Point> samples(const Shape& s, int dimension, int count, std::mt19937& rng) {
  const Box b = s.bounds();
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<Point> out;
  for (int tries = 0; tries < 400 * count && static_cast<int>(out.size()) < count; ++tries) {
    Point p{b.lo.x + U(rng) * (b.hi.x - b.lo.x), b.lo.y + U(rng) * (b.hi.y - b.lo.y),
            dimension == 3 ? b.lo.z + U(rng) * (b.hi.z - b.lo.z) : 0.0};
    if (s.depth(p) >= 0.0) out.push_back(p);
  }
  return out;
}

Point random_direction(int dimension, std::mt19937& rng) {
  std::normal_distribution<double> N;
  return {N(rng), N(rng), dimension == 3 ? N(rng) : 0.0};
}

class EveryShape : public ::testing::TestWithParam<int> {};

TEST_P(EveryShape, SupportIsTheMaximumOverTheSet) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(7);
  const auto pts = samples(*c.shape, c.dimension, 3000, rng);
  ASSERT_GT(pts.size(), 500u) << c.name;
  const Point origin{0.5, -0.25, 0.125};
  for (int i = 0; i < 200; ++i) {
    const Point u = random_direction(c.dimension, rng);
    const double h = c.shape->support(u, origin).value;
    double best = -1e300;
    for (Point p : pts) best = std::max(best, dot(u, p - origin));
    EXPECT_GE(h, best - 1e-9) << c.name;
    // The support point lies in the shape and attains it (a cut shape's only nearly: it is the
    // base's support point moved into the envelope).
    const Point q = c.shape->support_point(u);
    EXPECT_LE(c.shape->distance_to(q), 1e-7) << c.name;
    EXPECT_LE(dot(u, q - origin), h + 1e-9 * norm(u) * (1 + c.shape->size())) << c.name;
    if (c.name.find("clipped") == std::string::npos) {
      EXPECT_NEAR(dot(u, q - origin), h, 1e-9 * norm(u) * (1 + c.shape->size())) << c.name;
    }
    // Sampling gets close to the maximum.
    EXPECT_LE(h - best, 0.25 * norm(u) * c.shape->size()) << c.name;
  }
}

TEST_P(EveryShape, ProjectionIsTheNearestPoint) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(8);
  const auto pts = samples(*c.shape, c.dimension, 1000, rng);
  const Box b = c.shape->bounds();
  std::uniform_real_distribution<double> U(-1.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    const Point q{b.lo.x + U(rng) * (b.hi.x - b.lo.x), b.lo.y + U(rng) * (b.hi.y - b.lo.y),
                  c.dimension == 3 ? b.lo.z + U(rng) * (b.hi.z - b.lo.z) : 0.0};
    const Point p = c.shape->project(q);
    EXPECT_LE(c.shape->distance_to(p), 1e-9 * (1 + c.shape->size())) << c.name;
    EXPECT_GE(c.shape->depth(p), -1e-7 * (1 + c.shape->size())) << c.name;
    for (Point s : pts) EXPECT_LE(distance(q, p), distance(q, s) + 1e-7) << c.name;
  }
}

TEST_P(EveryShape, DetourIsNoLongerThanThroughAnySample) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(9);
  const auto pts = samples(*c.shape, c.dimension, 1500, rng);
  const Point center = c.shape->anchor();
  const double far = 3.0 * c.shape->size() + 1.0;
  for (int i = 0; i < 40; ++i) {
    const Point a = center + far * random_direction(c.dimension, rng);
    const Point b = center + far * random_direction(c.dimension, rng);
    const Detour d = c.shape->best_point_between(a, b);
    EXPECT_LE(c.shape->distance_to(d.point), 1e-7 * (1 + c.shape->size())) << c.name;
    EXPECT_NEAR(d.cost, distance(a, d.point) + distance(d.point, b) - distance(a, b), 1e-9 * far)
        << c.name;
    for (Point s : pts)
      EXPECT_LE(d.cost, distance(a, s) + distance(s, b) - distance(a, b) + 1e-7 * far) << c.name;
    // Distance to the segment: never more than through a sample, zero when the detour is.
    const double seg = c.shape->distance_to_segment(a, b);
    if (d.cost == 0.0) {
      EXPECT_LE(seg, 1e-9 * far) << c.name;
    }
    for (Point s : pts) {
      const Point on = geometry::closest_on_segment(a, b, s);
      EXPECT_LE(seg, distance(on, s) + 1e-7 * far) << c.name;
    }
  }
}

// detour_at_least never above the detour found (which is no longer than through any sample),
// and above 0 for most legs that pass far from the shape: the searches skip those.
TEST_P(EveryShape, DetourBoundIsBelowTheDetourAndRulesOutFarLegs) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> scale(0.0, 4.0);
  const Point center = c.shape->anchor();
  int positive = 0;
  for (int i = 0; i < 400; ++i) {
    const double far = scale(rng) * (c.shape->size() + 1.0);
    const Point a = center + far * random_direction(c.dimension, rng);
    const Point b = i % 8 == 0 ? a : center + far * random_direction(c.dimension, rng);
    const double bound = c.shape->detour_at_least(a, b);
    EXPECT_LE(bound, c.shape->best_point_between(a, b).cost + 1e-9 * (1 + far))
        << c.name << " " << i;
    if (bound > 0.0) ++positive;
  }
  EXPECT_GT(positive, 100) << c.name;
}

// The barrier's detours are remembered per shape: a shape made where a freed one was (the same
// address, another size) gets its own detour, and asking twice gives the same answer.
TEST(Shapes, RememberedDetoursBelongToTheirShape) {
  const Point a{-20, 3, 4}, b{20, 3, 4};
  int reused = 0;
  const void* last = nullptr;
  for (int i = 0; i < 40; ++i) {
    const double range = 12.0 - 0.25 * i;  // shrinking: an older cone's point lies outside
    const ShapePtr cone = shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 30, range);
    if (cone.get() == last) ++reused;
    last = cone.get();
    const Detour d = cone->best_point_between(a, b);
    EXPECT_LE(cone->distance_to(d.point), 1e-7 * range) << "range " << range;
    EXPECT_LE(norm(d.point), range * (1 + 1e-9)) << "range " << range;
    const Detour again = cone->best_point_between(a, b);
    EXPECT_EQ(again.point, d.point);
    EXPECT_EQ(again.cost, d.cost);
  }
  RecordProperty("addresses_reused", reused);
}

// near_segment against distance_to_segment, away from the boundary where rounding decides: the
// segments pass at random distances, some through the shape, some of zero length.
TEST_P(EveryShape, NearSegmentAgreesWithTheDistance) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> scale(0.0, 3.0);
  const Point center = c.shape->anchor();
  int near = 0, beyond = 0;
  for (int i = 0; i < 400; ++i) {
    const double far = scale(rng) * c.shape->size() + 0.1;
    const Point a = center + far * random_direction(c.dimension, rng);
    const Point b = i % 10 == 0 ? a : center + far * random_direction(c.dimension, rng);
    const double d = c.shape->distance_to_segment(a, b);
    const double enough = i % 3 == 0 ? 0.0 : scale(rng) * c.shape->size();
    if (std::abs(d - enough) <= 1e-9 * (1 + far)) continue;
    const bool is_near = c.shape->near_segment(Segment::between(a, b), enough);
    EXPECT_EQ(is_near, d <= enough) << c.name << " " << i;
    ++(is_near ? near : beyond);
  }
  EXPECT_GT(near, 0) << c.name;
  EXPECT_GT(beyond, 0) << c.name;
}

// From a point to the shape and back (a = b): the projection, at twice the distance. Found by
// the fleet search: a disk's detour between two equal points fell outside the disk (rounding
// made the two directions look independent).
TEST_P(EveryShape, DetourBetweenAPointAndItselfIsTheRoundTrip) {
  const Case c = cases()[GetParam()];
  std::mt19937 rng(11);
  const Point center = c.shape->anchor();
  for (int i = 0; i < 40; ++i) {
    const double far = (0.5 + 3.0 * i / 40.0) * (c.shape->size() + 1.0);
    const Point a = Point{0.1, 0.1, c.dimension == 3 ? 0.1 : 0.0} + center +
                    far * random_direction(c.dimension, rng);
    const Detour d = c.shape->best_point_between(a, a);
    EXPECT_LE(c.shape->distance_to(d.point), 1e-7 * (1 + c.shape->size())) << c.name;
    EXPECT_NEAR(d.cost, 2.0 * c.shape->distance_to(a), 1e-7 * (1 + far)) << c.name;
  }
}

TEST_P(EveryShape, AnchorIsStrictlyInsideEveryBarrierTerm) {
  const Case c = cases()[GetParam()];
  EXPECT_GT(c.shape->depth(c.shape->anchor()), 0.0) << c.name;
  std::vector<Constraint> raw;
  c.shape->constraints(raw);
  std::vector<shapes::Term<3>> terms;
  for (const Constraint& k : raw) terms.push_back(shapes::to_term<3>(k));
  EXPECT_TRUE(shapes::strictly_inside<3>(terms, shapes::Term<3>::Vec::Zero())) << c.name;
  // The terms describe the set: a sample point is inside all, a far point outside one.
  std::mt19937 rng(10);
  for (Point p : samples(*c.shape, c.dimension, 200, rng)) {
    if (c.shape->depth(p) < 1e-6) continue;
    EXPECT_TRUE(shapes::strictly_inside<3>(terms, shapes::to_vec<3>(p - c.shape->anchor())))
        << c.name;
  }
  const Point out = c.shape->anchor() + Point{3 * c.shape->size() + 1, 0, 0};
  EXPECT_FALSE(shapes::strictly_inside<3>(terms, shapes::to_vec<3>(out - c.shape->anchor())));
}

INSTANTIATE_TEST_SUITE_P(Shapes, EveryShape, ::testing::Range(0, 7));

// Random instances of one shape kind: the optimizer's tour is feasible and certified to 1e-9,
// and no longer than cyclic coordinate descent (each point moved to its best place; it may stall
// above the optimum).
Instance random_shapes(const std::string& kind, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 40.0), A(0.0, 2 * std::numbers::pi), S(1.0, 4.0);
  std::vector<Target> t;
  for (int i = 0; i < n; ++i) {
    const double x = U(rng), y = U(rng), z = U(rng), a = A(rng), s = S(rng);
    if (kind == "polygon") {
      std::vector<Point> v;
      const int m = 3 + i % 5;
      for (int k = 0; k < m; ++k) {
        const double th = a + 2 * std::numbers::pi * k / m;
        v.push_back({x + s * std::cos(th), y + 0.6 * s * std::sin(th), 0});
      }
      t.emplace_back(shapes::polygon(v));
    } else if (kind == "cone") {
      t.emplace_back(
          shapes::cone_cap({x, y, 0}, {std::cos(a), std::sin(a), 2.0}, 20 + 10 * s, 3 * s));
    } else {
      t.emplace_back(shapes::clip_to_envelope(
          shapes::cone_cap({x, y, 0.2 * z}, {0.3 * std::cos(a), 0.3 * std::sin(a), 1.0}, 35, 12), 6,
          9));
    }
  }
  return Instance(t, kind == "polygon" ? 2 : 3, kind);
}

class ShapeOptimizer : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ShapeOptimizer, CertifiedAndNoLongerThanCoordinateDescent) {
  const auto [kind, seed] = GetParam();
  const Instance inst = random_shapes(kind, 12, seed);
  std::vector<int> order(inst.size());
  std::iota(order.begin(), order.end(), 0);
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve(order);
  EXPECT_TRUE(r.converged) << kind;
  EXPECT_LE(r.lower_bound, r.length);
  EXPECT_LE(r.length - r.lower_bound, 1e-9 * r.length) << kind << " " << r.length;
  for (std::size_t k = 0; k < order.size(); ++k)
    EXPECT_LE(inst[order[k]].distance_to(r.points[k]), 1e-9) << kind;
  std::vector<Point> p;
  for (int id : order) p.push_back(inst[id].anchor());
  const int m = static_cast<int>(order.size());
  for (int sweep = 0; sweep < 300; ++sweep)
    for (int k = 0; k < m; ++k)
      p[k] = inst[order[k]].shape().best_point_between(p[(k + m - 1) % m], p[(k + 1) % m]).point;
  EXPECT_LE(r.length, closed_length(p) + 1e-9 * r.length) << kind;
  // A warm re-solve from the optimum stays there.
  const OrderOptimum w = opt.solve(order, r.points);
  EXPECT_NEAR(w.length, r.length, 1e-8 * r.length);
}

INSTANTIATE_TEST_SUITE_P(Kinds, ShapeOptimizer,
                         ::testing::Combine(::testing::Values("polygon", "cone", "clipped"),
                                            ::testing::Range(1, 5)));

TEST(Shapes, RejectBadData) {
  EXPECT_THROW(shapes::polygon({{0, 0, 0}, {1, 0, 0}}), InputError);
  EXPECT_THROW(shapes::polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), InputError);
  EXPECT_THROW(shapes::polygon({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}), InputError);
  // A pentagram turns the same way at every vertex but twice around.
  std::vector<Point> star;
  for (int k = 0; k < 5; ++k)
    star.push_back(
        {std::cos(4 * std::numbers::pi * k / 5), std::sin(4 * std::numbers::pi * k / 5), 0});
  EXPECT_THROW(shapes::polygon(star), InputError);
  EXPECT_THROW(shapes::cone_cap({0, 0, 0}, {0, 0, 0}, 30, 1), InputError);
  EXPECT_THROW(shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 90, 1), InputError);
  EXPECT_THROW(shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 30, 0), InputError);
  EXPECT_THROW(shapes::clip_to_envelope(shapes::cone_cap({0, 0, 0}, {0, 0, 1}, 30, 10), 11, 20),
               InputError);
  EXPECT_THROW(shapes::disk({0, 0, 0}, -1), InputError);
  // Either orientation of a polygon is the same set.
  const ShapePtr cw = shapes::polygon({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});
  EXPECT_GT(cw->depth({0.5, 0.5, 0}), 0.49);
}

}  // namespace
}  // namespace tspcn
