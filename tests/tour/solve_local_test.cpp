// The fixed-order optimizer's re-solve after a local change (solve_local, carry_over): certified,
// the whole order's optimum to the gap, and windows only where the change is local.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "test_support.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/io.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {
namespace {

std::vector<int> identity(std::size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

// Random disks, radius 0.5 to 2, centres in a square of side 10 sqrt(n).
Instance random_disks(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  const double side = 10.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> U(0, side), R(0.5, 2.0);
  std::vector<Target> t;
  for (int i = 0; i < n; ++i) t.push_back(tspcn::testing::disk({U(rng), U(rng), 0, R(rng)}));
  return Instance(t, 2, "random");
}

// A good order: nearest neighbour through the centres, then 2-opt on them.
std::vector<int> good_order(const Instance& inst) {
  const int n = static_cast<int>(inst.size());
  std::vector<int> order{0};
  std::vector<char> used(n, 0);
  used[0] = 1;
  for (int k = 1; k < n; ++k) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[j] && (best < 0 || distance(inst[order.back()].anchor(), inst[j].anchor()) <
                                       distance(inst[order.back()].anchor(), inst[best].anchor())))
        best = j;
    used[best] = 1;
    order.push_back(best);
  }
  auto d = [&](int a, int b) { return distance(inst[a].anchor(), inst[b].anchor()); };
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i + 2 < n; ++i)
      for (int j = i + 2; j < n; ++j) {
        const int a = order[i], b = order[i + 1], c = order[j], e = order[(j + 1) % n];
        if (d(a, c) + d(b, e) < d(a, b) + d(c, e) - 1e-12) {
          std::reverse(order.begin() + i + 1, order.begin() + j + 1);
          improved = true;
        }
      }
  }
  return order;
}

enum class Move { kTwoOpt, kOrOpt };

// A random 2-opt move (a segment of 2 to 12 reversed) or Or-opt move (1 to 3 targets moved 2 to
// 10 positions on), anywhere, also across the order's start.
std::vector<int> moved(const std::vector<int>& order, Move move, std::mt19937_64& rng) {
  const int m = static_cast<int>(order.size());
  std::vector<int> rotated(order);
  const int shift = std::uniform_int_distribution<int>(0, m - 1)(rng);
  std::rotate(rotated.begin(), rotated.begin() + shift, rotated.end());
  if (move == Move::kTwoOpt) {
    const int length = std::uniform_int_distribution<int>(2, 12)(rng);
    std::reverse(rotated.begin() + 1, rotated.begin() + 1 + length);
  } else {
    const int length = std::uniform_int_distribution<int>(1, 3)(rng);
    const int by = std::uniform_int_distribution<int>(2, 10)(rng);
    std::rotate(rotated.begin() + 1, rotated.begin() + 1 + length,
                rotated.begin() + 1 + length + by);
  }
  std::rotate(rotated.begin(), rotated.begin() + (m - shift) % m, rotated.end());
  return rotated;
}

void expect_same_optimum(const Instance& inst, const std::vector<int>& order,
                         const OrderOptimum& local, const OrderOptimum& whole) {
  ASSERT_EQ(local.points.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    EXPECT_LE(inst[order[k]].shape().distance_to(local.points[k]), 1e-9) << "position " << k;
  EXPECT_TRUE(local.converged);
  EXPECT_NEAR(local.length, closed_length(local.points), 1e-12 * local.length);
  EXPECT_LE(local.lower_bound, local.length);
  EXPECT_LE(local.length - local.lower_bound, 1e-9 * local.length);
  EXPECT_LE(local.lower_bound, whole.length);  // both bounds hold for both
  EXPECT_LE(whole.lower_bound, local.length);
}

// `next` re-solved by solve_local from the optimum `base` of `order`, checked against a whole
// solve of `next`.
OrderOptimum resolve_checked(FixedOrderOptimizer& opt, const Instance& inst,
                             const std::vector<int>& order, const OrderOptimum& base,
                             const std::vector<int>& next) {
  const CarriedOver carried = carry_over(inst, order, base, next);
  EXPECT_FALSE(carried.changed.empty());
  OrderOptimum local = opt.solve_local(next, carried.points, carried.directions, carried.changed);
  expect_same_optimum(inst, next, local, opt.solve(next));
  return local;
}

class SolveLocal : public ::testing::TestWithParam<int> {};

TEST_P(SolveLocal, TwoOptAndOrOptMovesGiveTheCertifiedOptimum) {
  const int n = 60 + 40 * (GetParam() % 6);
  const Instance inst = random_disks(n, GetParam());
  FixedOrderOptimizer opt(inst);
  std::mt19937_64 rng(GetParam());
  const std::vector<int> order = good_order(inst);
  const OrderOptimum base = opt.solve(order);
  ASSERT_EQ(base.directions.size(), order.size());
  int windows_only = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Move move = trial % 2 == 0 ? Move::kTwoOpt : Move::kOrOpt;
    const OrderOptimum local = resolve_checked(opt, inst, order, base, moved(order, move, rng));
    windows_only += local.window_points < n;
  }
  // Nearly every move is re-solved by its windows alone (measured: 20 of 20 on every seed).
  EXPECT_GE(windows_only, 18);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SolveLocal, ::testing::Range(1, 13));

TEST(SolveLocal, BenchmarkInstanceWithOverlappingDisks) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team2_200.cetsp"));
  FixedOrderOptimizer opt(inst);
  const std::vector<int> order = good_order(inst);
  const OrderOptimum base = opt.solve(order);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial)
    resolve_checked(opt, inst, order, base,
                    moved(order, trial % 2 ? Move::kOrOpt : Move::kTwoOpt, rng));
}

TEST(SolveLocal, AnInsertedTargetStartsAtItsAnchor) {
  const Instance inst = random_disks(120, 3);
  FixedOrderOptimizer opt(inst);
  std::vector<int> order = good_order(inst);
  const int inserted = order[70];
  order.erase(order.begin() + 70);
  const OrderOptimum base = opt.solve(order);
  std::vector<int> next = order;
  next.insert(next.begin() + 70, inserted);
  EXPECT_EQ(carry_over(inst, order, base, next).points[70].x, inst[inserted].anchor().x);
  resolve_checked(opt, inst, order, base, next);
}

TEST(SolveLocal, NothingChangedIsSolvedWholeAndBadInputIsRefused) {
  const Instance inst = random_disks(40, 4);
  FixedOrderOptimizer opt(inst);
  const auto order = identity(inst.size());
  const OrderOptimum base = opt.solve(order);
  const OrderOptimum same = opt.solve_local(order, base.points, base.directions, {});
  EXPECT_EQ(same.window_points, 40);
  EXPECT_TRUE(same.converged);
  EXPECT_THROW(opt.solve_local(order, base.points, {}, std::vector<int>{3}), std::invalid_argument);
  EXPECT_THROW(opt.solve_local(order, base.points, base.directions, std::vector<int>{40}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tspcn
