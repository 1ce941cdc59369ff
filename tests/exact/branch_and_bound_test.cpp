// The exact method: proven optima equal to brute force over all orders, certified bounds on a
// real instance when stopped early, clean stops by node budget and memory limit, depth first at the
// memory limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "test_support.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/io.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

// Mixed radii, some points (radius 0), often overlapping; a depot in every other instance.
Instance random_instance(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 20.0), radius(0.2, 4.0);
  std::vector<Target> t;
  if (seed % 2 == 0) t.push_back(Target::depot({10.0, 10.0, 0.0}));
  while (static_cast<int>(t.size()) < n) {
    const double r = rng() % 4 == 0 ? 0.0 : radius(rng);
    t.push_back(tspcn::testing::disk({coord(rng), coord(rng), 0.0}, r));
  }
  return Instance(t, 2, "random");
}

SolveOptions exact_options() {
  SolveOptions o;
  o.method = "exact";
  o.time_limit = 0.0;
  o.max_iterations = 1'000'000;  // deterministic incumbent, a node budget never reached here
  return o;
}

void expect_valid(const Instance& inst, const Tour& tour) {
  std::vector<int> ids = tour.order;
  std::sort(ids.begin(), ids.end());
  for (int i = 0; i < static_cast<int>(inst.size()); ++i) ASSERT_EQ(ids[i], i);
  for (std::size_t k = 0; k < tour.order.size(); ++k) {
    const Target& t = inst[tour.order[k]];
    EXPECT_LE(distance(tour.points[k], tspcn::testing::center(t)),
              tspcn::testing::radius(t) + 1e-9 * inst.diameter());
  }
}

class ExactAgainstBruteForce : public ::testing::TestWithParam<unsigned> {};

TEST_P(ExactAgainstBruteForce, ProvesTheOptimum) {
  const unsigned seed = GetParam();
  const int n = seed <= 2 ? 9 : 3 + static_cast<int>(seed % 6);  // 3..8, and two with 9
  const Instance inst = random_instance(n, seed);
  const double expected = tspcn::testing::brute_force(inst);
  const SolveResult r = solve(inst, exact_options());
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.status, "optimal");
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_NEAR(r.tour.length, expected, 1e-6 * expected + 1e-9);
  EXPECT_LE(*r.lower_bound, expected * (1 + 1e-9) + 1e-12);
  EXPECT_GE(*r.lower_bound, r.tour.length * (1 - 1e-6) - 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ExactAgainstBruteForce, ::testing::Range(1u, 41u));

// Several threads: batches of open nodes processed in parallel prove the same optima.
class ExactThreadsAgainstBruteForce : public ::testing::TestWithParam<unsigned> {};

TEST_P(ExactThreadsAgainstBruteForce, ProvesTheOptimum) {
  const unsigned seed = GetParam();
  const Instance inst = random_instance(6 + static_cast<int>(seed % 4), seed);  // 6..9
  const double expected = tspcn::testing::brute_force(inst);
  SolveOptions o = exact_options();
  o.threads = 2 + static_cast<int>(seed % 2);
  const SolveResult r = solve(inst, o);
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.status, "optimal");
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_NEAR(r.tour.length, expected, 1e-6 * expected + 1e-9);
  EXPECT_LE(*r.lower_bound, expected * (1 + 1e-9) + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ExactThreadsAgainstBruteForce, ::testing::Range(1u, 21u));

// Thirty disks, thousands of nodes: one thread and three prove the same optimum, and with
// three threads a node budget gives the same tour and bound on every run.
TEST(Exact, ThreadsProveTheSameOptimumAndRepeatUnderANodeBudget) {
  const Instance inst = random_instance(30, 99);
  SolveOptions o = exact_options();
  const SolveResult one = solve(inst, o);
  ASSERT_EQ(one.status, "optimal");
  o.threads = 3;
  const SolveResult three = solve(inst, o);
  expect_valid(inst, three.tour);
  EXPECT_EQ(three.status, "optimal");
  EXPECT_NEAR(three.tour.length, one.tour.length, 2e-6 * one.tour.length);
  EXPECT_LE(*three.lower_bound, one.tour.length * (1 + 1e-9));
  o.max_iterations = 150;  // nodes: stopped well before the proof
  const SolveResult a = solve(inst, o), b = solve(inst, o);
  EXPECT_EQ(a.stop_reason, "iteration limit");
  EXPECT_EQ(a.tour.order, b.tour.order);
  EXPECT_EQ(a.tour.length, b.tour.length);
  EXPECT_EQ(a.lower_bound, b.lower_bound);
  EXPECT_EQ(a.statistics.newton_steps, b.statistics.newton_steps);
  EXPECT_LE(*a.lower_bound, one.tour.length * (1 + 1e-9));
}

// At the memory limit a search with threads goes depth first (one node at a time) and back.
TEST(Exact, WithThreadsAtTheMemoryLimitTheSearchGoesDepthFirst) {
  const Instance inst = random_instance(30, 99);
  SolveOptions o = exact_options();
  const SolveResult free = solve(inst, o);
  o.threads = 2;
  o.exact.memory_limit_mb = 0.005;
  const SolveResult tight = solve(inst, o);
  expect_valid(inst, tight.tour);
  EXPECT_EQ(tight.status, "optimal");
  EXPECT_GT(tight.statistics.depth_first_nodes, 0);
  EXPECT_NEAR(tight.tour.length, free.tour.length, 2e-6 * free.tour.length);
}

TEST(Exact, StoppedEarlyOnTeam1_100ItsBoundStaysBelowThePublishedOptimum) {
  ReadOptions ro;
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team1_100.cetsp"));
  SolveOptions o = exact_options();
  o.max_iterations = 40;  // nodes: far from a proof
  const SolveResult r = solve(inst, o);
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.stop_reason, "iteration limit");
  EXPECT_EQ(r.status, "feasible");
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_GT(*r.lower_bound, 0.0);
  EXPECT_LE(*r.lower_bound, 307.336817 * (1 + 1e-9));  // proven optimum (Coutinho et al.)
  EXPECT_LT(*r.lower_bound, r.tour.length);
}

// Found by tests/mutation/run: a node budget of 1 on a small instance (no heuristic incumbent)
// wrote the empty tour, length 0, as optimal.
TEST(Exact, ANodeBudgetOfOneStillGivesATourAndABound) {
  for (unsigned seed : {1u, 2u, 5u}) {
    const Instance inst = random_instance(6, seed);
    SolveOptions o = exact_options();
    o.max_iterations = 1;
    const SolveResult r = solve(inst, o);
    ASSERT_EQ(r.tour.order.size(), inst.size());
    expect_valid(inst, r.tour);
    EXPECT_GT(r.tour.length, 0.0);
    ASSERT_TRUE(r.lower_bound.has_value());
    EXPECT_LE(*r.lower_bound, r.tour.length * (1 + 1e-9));
    EXPECT_LE(*r.lower_bound, tspcn::testing::brute_force(inst) * (1 + 1e-9) + 1e-12);
  }
}

TEST(Exact, TwiceTheMemoryLimitStopsWithABound) {
  const Instance inst = random_instance(30, 99);
  SolveOptions o = exact_options();
  o.exact.memory_limit_mb = 1e-3;  // about a kilobyte of open nodes: the root's children pass it
  const SolveResult r = solve(inst, o);
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.stop_reason, "memory limit");
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(*r.lower_bound, r.tour.length);
}

// At the memory limit the search goes depth first and still proves the optimum, the same one.
TEST(Exact, AtTheMemoryLimitTheSearchGoesDepthFirst) {
  const Instance inst = random_instance(30, 99);
  SolveOptions o = exact_options();
  const SolveResult free = solve(inst, o);
  ASSERT_EQ(free.status, "optimal");
  EXPECT_EQ(free.statistics.depth_first_nodes, 0);
  o.exact.memory_limit_mb = 0.005;  // about a dozen open nodes
  const SolveResult tight = solve(inst, o);
  expect_valid(inst, tight.tour);
  EXPECT_EQ(tight.status, "optimal");
  EXPECT_GT(tight.statistics.depth_first_nodes, 0);  // measured: 31 of the 389 nodes
  EXPECT_NEAR(tight.tour.length, free.tour.length, 2e-6 * free.tour.length);
  EXPECT_LE(*tight.lower_bound, free.tour.length);
}

// Found by a random stress run: disks on a grid, two of them nested in larger ones with the
// same centre. A child solved when it came off the heap and then sent back by its look-ahead
// kept its warm-start points instead of its optimum; expanded later from those, its tour touched
// every disk, and the branching disk was -1 (a crash).
TEST(Exact, ANodeSentBackByItsLookAheadIsExpandedFromItsOptimum) {
  using tspcn::testing::disk;
  const Instance inst(
      {Target::depot({56.34124523396045, 94.29256830370298, 0.0}), disk({30, 30, 0}, 4.99),
       disk({20, 20, 0}, 5.01), disk({20, 0, 0}, 2), disk({0, 0, 0}, 4.99), disk({10, 20, 0}, 5),
       disk({20, 0, 0}, 5.01), disk({10, 20, 0}, 2)},
      2, "grid");
  const double expected = tspcn::testing::brute_force(inst);
  const SolveResult r = solve(inst, exact_options());
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.status, "optimal");
  EXPECT_NEAR(r.tour.length, expected, 1e-6 * expected);
}

// Disks that share a point: the optimum is a tour of length 0 (up to rounding, about 1e-14),
// proven although no relative gap says so; the bound is never negative (its rounding allowance
// had made it -6e-12, and the status "feasible" with a gap of 18,000 %).
TEST(Exact, DisksSharingAPointHaveAProvenTourOfLengthZero) {
  using tspcn::testing::disk;
  const Instance inst({disk({85.98155027682843, 96.90871301421932, 0.0}, 41.86960355652425),
                       disk({99.63831203397444, 34.05836405001175, 0.0}, 45.850819144994034),
                       disk({17.404902669222356, 25.138459032588823, 0.0}, 70.01319159111668),
                       disk({9.765592749936648, 69.2938524231861, 0.0}, 62.750161643887225)},
                      2, "sharing");
  const SolveResult r = solve(inst, exact_options());
  expect_valid(inst, r.tour);
  EXPECT_EQ(r.status, "optimal");
  EXPECT_LT(r.tour.length, 1e-9);
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_GE(*r.lower_bound, 0.0);
}

TEST(Exact, SameBudgetSameResult) {
  const Instance inst = random_instance(14, 7);
  SolveOptions o = exact_options();
  o.max_iterations = 300;
  const SolveResult a = solve(inst, o), b = solve(inst, o);
  EXPECT_EQ(a.tour.order, b.tour.order);
  EXPECT_EQ(a.tour.length, b.tour.length);
  EXPECT_EQ(a.lower_bound, b.lower_bound);
}

}  // namespace
}  // namespace tspcn
