#include "tspcn/fixed_order_optimizer.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "geometry/point_between.hpp"
#include "test_support.hpp"
#include "tspcn/io.hpp"
#include "tspcn/shapes.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {
namespace {

using testing::disks;

std::vector<int> identity(std::size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

void expect_feasible(const Instance& inst, const std::vector<int>& order, const OrderOptimum& r) {
  ASSERT_EQ(r.points.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Target& t = inst[order[k]];
    EXPECT_LE(distance(r.points[k], tspcn::testing::center(t)),
              tspcn::testing::radius(t) + 1e-12 * (1 + tspcn::testing::radius(t)))
        << "position " << k;
  }
  EXPECT_NEAR(r.length, closed_length(r.points), 1e-12 * (1 + r.length));
}

void expect_certified(const OrderOptimum& r, double rel = 1e-9) {
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.lower_bound, r.length);
  EXPECT_LE(r.length - r.lower_bound, rel * std::max(r.length, 1e-6))
      << r.length << " " << r.lower_bound;
}

// Solves the targets in index order and checks that every point lies in its disk.
OrderOptimum solve_in_index_order(const Instance& inst) {
  FixedOrderOptimizer opt(inst);
  const auto order = identity(inst.size());
  OrderOptimum r = opt.solve(order);
  expect_feasible(inst, order, r);
  return r;
}

TEST(FixedOrderOptimizer, TwoDisks) {
  const Instance inst = disks({{0, 0, 1}, {10, 0, 2}});
  const OrderOptimum r = solve_in_index_order(inst);
  expect_certified(r);
  EXPECT_NEAR(r.length, 14.0, 1e-8);
}

TEST(FixedOrderOptimizer, CollinearDisksMiddleOnePassedThrough) {
  const Instance inst = disks({{0, 0, 1}, {5, 0.5, 1}, {10, 0, 1}});
  const OrderOptimum r = solve_in_index_order(inst);
  expect_certified(r);
  EXPECT_NEAR(r.length, 16.0, 1e-8);
}

TEST(FixedOrderOptimizer, NestedDisks) {
  const Instance inst = disks({{0, 0, 5}, {1, 0, 1}, {20, 0, 1}});
  const OrderOptimum r = solve_in_index_order(inst);
  expect_certified(r);
  EXPECT_NEAR(r.length, 2 * (19.0 - 2.0), 1e-8);
}

TEST(FixedOrderOptimizer, AllDisksThroughOnePointGiveLengthZero) {
  const Instance inst = disks({{1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {0, -1, 1}, {0.5, 0.5, 0.8}});
  const OrderOptimum r = solve_in_index_order(inst);
  EXPECT_LT(r.length, 1e-6);
  EXPECT_LE(r.lower_bound, r.length);
}

TEST(FixedOrderOptimizer, RadiusZeroIsThePolygon) {
  const Instance inst = disks({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const OrderOptimum r = solve_in_index_order(inst);
  EXPECT_DOUBLE_EQ(r.length, 4.0);
  expect_certified(r);
}

TEST(FixedOrderOptimizer, CoincidentCenters) {
  const Instance inst = disks({{0, 0, 1}, {0, 0, 1}, {10, 0, 0}});
  const OrderOptimum r = solve_in_index_order(inst);
  expect_certified(r);
  EXPECT_NEAR(r.length, 18.0, 1e-8);
}

TEST(FixedOrderOptimizer, SingleTarget) {
  const Instance inst = disks({{3, 4, 1}});
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve(identity(1));
  EXPECT_EQ(r.length, 0.0);
  EXPECT_EQ(r.lower_bound, 0.0);
}

TEST(FixedOrderOptimizer, Balls) {
  std::vector<Target> t{tspcn::testing::ball({0, 0, 0}, 1), tspcn::testing::ball({0, 0, 10}, 1),
                        tspcn::testing::ball({0, 0.5, 5}, 1)};
  const Instance inst(t, 3);
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve(identity(3));
  expect_certified(r);
  EXPECT_NEAR(r.length, 16.0, 1e-8);
}

// An independent reference: cyclic coordinate descent, each point moved to its best place
// between its neighbours, many sweeps. Never shorter than the optimum.
double coordinate_descent(const Instance& inst, const std::vector<int>& order, int sweeps) {
  std::vector<Point> p;
  for (int id : order) p.push_back(tspcn::testing::center(inst[id]));
  const int m = static_cast<int>(order.size());
  for (int s = 0; s < sweeps; ++s)
    for (int k = 0; k < m; ++k)
      p[k] = geometry::best_point_between(inst[order[k]], p[(k + m - 1) % m], p[(k + 1) % m]).point;
  return closed_length(p);
}

class RandomInstances : public ::testing::TestWithParam<int> {};

TEST_P(RandomInstances, CertifiedAndNoWorseThanCoordinateDescent) {
  std::mt19937_64 rng(GetParam());
  std::uniform_real_distribution<double> U(0, 20), R(0, 3);
  const int n = 5 + GetParam() % 40;
  std::vector<Target> t;
  for (int i = 0; i < n; ++i)
    t.push_back(tspcn::testing::disk(
        {U(rng), U(rng), 0, GetParam() % 3 == 0 && i % 4 == 0 ? 0.0 : R(rng)}));
  const Instance inst(t, 2);
  auto order = identity(n);
  std::shuffle(order.begin(), order.end(), rng);
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve(order);
  expect_feasible(inst, order, r);
  expect_certified(r);
  const double reference = coordinate_descent(inst, order, 2000);
  EXPECT_LE(r.length, reference + 1e-9 * reference);
  EXPECT_LE(r.lower_bound, reference);
  // Warm start from the solution after swapping two neighbours: same optimum as cold.
  std::swap(order[1], order[2]);
  std::vector<Point> warm = r.points;
  std::swap(warm[1], warm[2]);
  const OrderOptimum cold = opt.solve(order);
  const OrderOptimum hot = opt.solve(order, warm);
  expect_certified(hot);
  EXPECT_NEAR(hot.length, cold.length, 2e-9 * cold.length);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomInstances, ::testing::Range(1, 31));

TEST(FixedOrderOptimizer, WindowSolveMatchesFullSolveAfterLocalChange) {
  ReadOptions o;
  const Instance inst =
      read_instance(testing::shared_path("benchmarks/mennell/team2_200.cetsp"), o);
  auto order = identity(inst.size());
  FixedOrderOptimizer opt(inst);
  const OrderOptimum base = opt.solve(order);
  std::swap(order[50], order[51]);
  std::vector<Point> points = base.points;
  std::swap(points[50], points[51]);
  const double before = closed_length(points);
  const double window = opt.optimize_window(order, points, 40, 22);
  EXPECT_LE(window, before + 1e-12 * before);
  const OrderOptimum full = opt.solve(order);
  EXPECT_GE(window, full.lower_bound);
  EXPECT_NEAR(window, full.length, 1e-4 * full.length);
}

// A warm start that leaves a corner far round its disk's boundary from where it belongs (here a
// right angle off): the step slides along the boundary, so the solve takes about as many Newton
// steps as a cold one (26 against 25). A straight step leaves the disk by its tangent, and the
// barrier holds it to about the square root of the slack: 106 steps before curved steps.
TEST(FixedOrderOptimizer, WarmCornerSlidesAlongItsBoundary) {
  const Instance inst = disks({{-3, 3, 0.1}, {0, 0, 1}, {3, 3, 0.1}, {0, 8, 0.1}});
  FixedOrderOptimizer opt(inst);
  const auto order = identity(inst.size());
  const OrderOptimum cold = opt.solve(order);
  expect_certified(cold);
  std::vector<Point> warm = cold.points;
  warm[1] = {1.0, 0.0};  // on the boundary, a quarter circle from the corner's place (0, 1)
  const OrderOptimum r = opt.solve(order, warm);
  expect_feasible(inst, order, r);
  expect_certified(r);
  EXPECT_NEAR(r.length, cold.length, 1e-8 * cold.length);
  EXPECT_LE(r.newton_steps, 2 * cold.newton_steps + 20);
}

TEST(FixedOrderOptimizer, BenchmarkInstanceCertified) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/bubbles3.cetsp"));
  FixedOrderOptimizer opt(inst);
  const auto order = identity(inst.size());
  const OrderOptimum r = opt.solve(order);
  expect_feasible(inst, order, r);
  expect_certified(r);
}

TEST(CertifiedOrderBound, AnyUnitDirectionsGiveABound) {
  const Instance inst = disks({{0, 0, 1}, {10, 0, 2}, {5, 8, 1}});
  const auto order = identity(3);
  FixedOrderOptimizer opt(inst);
  const double optimum = opt.solve(order).length;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Point> w;
    for (int k = 0; k < 3; ++k) w.push_back({N(rng), N(rng), 0});  // scaled into the ball inside
    EXPECT_LE(certified_order_bound(inst, order, w), optimum + 1e-12);
  }
}

}  // namespace
}  // namespace tspcn

namespace tspcn {
namespace {

// Open paths: certified, no longer than coordinate descent on the path (the end points move to
// the point of their disk nearest their one neighbour), never longer than the closed tour.
class RandomPaths : public ::testing::TestWithParam<int> {};

TEST_P(RandomPaths, CertifiedAndNoLongerThanCoordinateDescent) {
  std::mt19937 rng(100 + GetParam());
  std::uniform_real_distribution<double> U(0.0, 30.0), R(0.3, 3.0);
  std::vector<Target> t;
  const bool fixed_ends = GetParam() % 2 == 0;
  if (fixed_ends) t.push_back(Target::depot({0, 0, 0}));
  for (int i = 0; i < 15; ++i) t.push_back(tspcn::testing::disk({U(rng), U(rng), 0, R(rng)}));
  if (fixed_ends) t.push_back(Target(shapes::point({30, 30, 0})));
  const Instance inst(t, 2, "paths");
  std::vector<int> order(inst.size());
  std::iota(order.begin(), order.end(), 0);
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve_path(order);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.lower_bound, r.length);
  EXPECT_LE(r.length - r.lower_bound, 1e-9 * r.length) << r.length << " " << r.lower_bound;
  EXPECT_NEAR(r.length, path_length(r.points), 1e-12 * r.length);
  for (std::size_t k = 0; k < order.size(); ++k)
    EXPECT_LE(inst[order[k]].distance_to(r.points[k]), 1e-9 * inst.diameter());
  std::vector<Point> p;
  for (int id : order) p.push_back(inst[id].anchor());
  const int m = static_cast<int>(order.size());
  for (int sweep = 0; sweep < 2000; ++sweep)
    for (int k = 0; k < m; ++k) {
      const Shape& s = inst[order[k]].shape();
      if (k == 0)
        p[k] = s.project(p[1]);
      else if (k == m - 1)
        p[k] = s.project(p[m - 2]);
      else
        p[k] = s.best_point_between(p[k - 1], p[k + 1]).point;
    }
  EXPECT_LE(r.length, path_length(p) + 1e-9 * r.length);
  EXPECT_LE(r.length, opt.solve(order).length);
  // Warm from its own points it stays.
  EXPECT_NEAR(opt.solve_path(order, r.points).length, r.length, 1e-8 * r.length);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPaths, ::testing::Range(1, 11));

TEST(FixedOrderPaths, StraightThroughDisksOnTheSegment) {
  const Instance inst({Target::depot({0, 0, 0}), tspcn::testing::disk({3, 1, 0}, 1.5),
                       tspcn::testing::disk({6, -1, 0}, 1.5), Target(shapes::point({10, 0, 0}))},
                      2, "line");
  FixedOrderOptimizer opt(inst);
  const OrderOptimum r = opt.solve_path(std::vector<int>{0, 1, 2, 3});
  EXPECT_NEAR(r.length, 10.0, 1e-8);
  EXPECT_NEAR(r.lower_bound, 10.0, 1e-8);
}

}  // namespace
}  // namespace tspcn
