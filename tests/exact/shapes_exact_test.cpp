// The exact method on every shape: it proves the optimum that brute force over all orders finds;
// and for polygons, opt(circumscribed m-gons) <= opt(disks) <= opt(inscribed m-gons).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <numeric>
#include <random>

#include "test_support.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/shapes.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

SolveResult exact(const Instance& inst) {
  SolveOptions o;
  o.method = "exact";
  o.time_limit = 60;
  o.max_iterations = 2000;
  return solve(inst, o);
}

Point regular(Point c, double circumradius, int m, int k, double turn) {
  const double a = turn + 2.0 * std::numbers::pi * k / m;
  return {c.x + circumradius * std::cos(a), c.y + circumradius * std::sin(a), 0.0};
}

ShapePtr regular_polygon(Point c, double circumradius, int m, double turn) {
  std::vector<Point> v;
  for (int k = 0; k < m; ++k) v.push_back(regular(c, circumradius, m, k, turn));
  return shapes::polygon(v);
}

Instance random_instance(const std::string& kind, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 20.0), R(0.5, 3.0), A(0.0, 2 * std::numbers::pi);
  std::vector<Target> t;
  if (seed % 2 == 0) t.push_back(Target::depot({10.0, 10.0, kind == "polygon" ? 0.0 : 5.0}));
  for (int i = 0; i < n; ++i) {
    const double x = U(rng), y = U(rng), r = R(rng), a = A(rng);
    if (kind == "polygon")
      t.emplace_back(regular_polygon({x, y, 0}, r, 3 + i % 4, a));
    else if (kind == "cone")
      t.emplace_back(
          shapes::cone_cap({x, y, 0}, {std::cos(a), std::sin(a), 3.0}, 20 + 8 * r, 2 * r));
    else
      t.emplace_back(shapes::clip_to_envelope(
          shapes::cone_cap({x, y, 0}, {0.2 * std::cos(a), 0.2 * std::sin(a), 1.0}, 30, 8), 3, 5));
  }
  return Instance(t, kind == "polygon" ? 2 : 3, kind);
}

class ExactOnShapes : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ExactOnShapes, ProvesTheBruteForceOptimum) {
  const auto [kind, seed] = GetParam();
  const Instance inst = random_instance(kind, 5 + seed % 2, seed);
  const double best = tspcn::testing::brute_force(inst);
  const SolveResult r = exact(inst);
  EXPECT_EQ(r.status, "optimal") << kind << " " << seed;
  EXPECT_NEAR(r.tour.length, best, 1e-6 * best) << kind << " " << seed;
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(*r.lower_bound, best * (1 + 1e-9));
  for (std::size_t k = 0; k < r.tour.order.size(); ++k)
    EXPECT_LE(inst[r.tour.order[k]].distance_to(r.tour.points[k]), 1e-9 * inst.diameter());
  // The heuristic (enumeration at this size) finds it too.
  SolveOptions h;
  h.time_limit = 30;
  h.max_iterations = 200;
  EXPECT_NEAR(solve(inst, h).tour.length, best, 1e-6 * best) << kind << " " << seed;
}

INSTANTIATE_TEST_SUITE_P(Kinds, ExactOnShapes,
                         ::testing::Combine(::testing::Values("polygon", "cone", "clipped"),
                                            ::testing::Range(1, 5)));

// A regular m-gon with circumradius r / cos(pi/m) contains the disk of radius r, one with
// circumradius r lies inside it: the optima are ordered, each proven by the exact method.
TEST(ExactOnShapes, PolygonsSandwichTheDisks) {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 30.0), R(1.0, 4.0), A(0.0, 1.0);
    std::vector<Point> centers;
    std::vector<double> radii, turns;
    for (int i = 0; i < 8; ++i) {
      const double x = U(rng), y = U(rng), r = R(rng), a = A(rng);
      centers.push_back({x, y, 0}), radii.push_back(r), turns.push_back(a);
    }
    auto build = [&](int m, double scale) {
      std::vector<Target> t;
      for (std::size_t i = 0; i < centers.size(); ++i) {
        if (m == 0)
          t.push_back(Target::disk(centers[i], radii[i]));
        else
          t.emplace_back(regular_polygon(centers[i], radii[i] * scale, m, turns[i]));
      }
      return Instance(t, 2, "sandwich");
    };
    const SolveResult disks = exact(build(0, 1.0));
    ASSERT_EQ(disks.status, "optimal");
    for (int m : {6, 12}) {
      const SolveResult outer = exact(build(m, 1.0 / std::cos(std::numbers::pi / m)));
      const SolveResult inner = exact(build(m, 1.0));
      ASSERT_EQ(outer.status, "optimal");
      ASSERT_EQ(inner.status, "optimal");
      EXPECT_LE(outer.tour.length, disks.tour.length * (1 + 1e-7)) << m << " " << seed;
      EXPECT_LE(disks.tour.length, inner.tour.length * (1 + 1e-7)) << m << " " << seed;
      EXPECT_LT(outer.tour.length, inner.tour.length) << m << " " << seed;
    }
  }
}

}  // namespace
}  // namespace tspcn
