#include "tspcn/solve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "test_support.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/io.hpp"

namespace tspcn {
namespace {

SolveOptions budget(long iterations, std::uint64_t seed = 1) {
  SolveOptions o;
  o.time_limit = 0;  // deterministic: the iteration budget alone stops the search
  o.max_iterations = iterations;
  o.seed = seed;
  return o;
}

void expect_valid_tour(const Instance& inst, const Tour& tour) {
  ASSERT_EQ(tour.order.size(), inst.size());
  std::vector<int> sorted = tour.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], static_cast<int>(i));
  for (std::size_t k = 0; k < tour.order.size(); ++k)
    EXPECT_TRUE(inst[tour.order[k]].contains(tour.points[k], 1e-9)) << "target " << tour.order[k];
  EXPECT_NEAR(tour.length, closed_length(tour.points), 1e-9 * (1 + tour.length));
}

class BruteForce : public ::testing::TestWithParam<int> {};

TEST_P(BruteForce, HeuristicFindsTheOptimumOfSmallInstances) {
  const int seed = GetParam();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 10), R(0, 2);
  const int n = 4 + seed % 4;  // 4..7 targets
  std::vector<Target> t;
  if (seed % 2) t.push_back(Target::depot({U(rng), U(rng), 0}));
  while (static_cast<int>(t.size()) < n)
    t.push_back(tspcn::testing::disk({U(rng), U(rng), 0, seed % 5 == 0 ? 0.0 : R(rng)}));
  const Instance inst(t, 2);
  const double optimum = tspcn::testing::brute_force(inst);
  const SolveResult r = solve(inst, budget(300, seed));
  expect_valid_tour(inst, r.tour);
  EXPECT_NEAR(r.tour.length, optimum, 1e-7 * std::max(optimum, 1.0)) << "seed " << seed;
}

INSTANTIATE_TEST_SUITE_P(Seeds, BruteForce, ::testing::Range(1, 41));

TEST(Solve, SameSeedAndBudgetSameTour) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team2_200.cetsp"));
  const SolveResult a = solve(inst, budget(400, 7));
  const SolveResult b = solve(inst, budget(400, 7));
  EXPECT_EQ(a.tour.order, b.tour.order);
  EXPECT_EQ(a.tour.length, b.tour.length);
  EXPECT_EQ(a.stop_reason, "iteration limit");
  EXPECT_EQ(a.statistics.iterations, 400);
  expect_valid_tour(inst, a.tour);
}

TEST(Solve, ThreadsWithTheSameSeedAndBudgetGiveTheSameTour) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team2_200.cetsp"));
  SolveOptions o = budget(450, 7);  // two exchanges (every 200 iterations) and a partial epoch
  o.threads = 3;
  const SolveResult a = solve(inst, o);
  const SolveResult b = solve(inst, o);
  expect_valid_tour(inst, a.tour);
  EXPECT_EQ(a.tour.order, b.tour.order);
  EXPECT_EQ(a.tour.length, b.tour.length);
  EXPECT_EQ(a.stop_reason, "iteration limit");
  EXPECT_EQ(a.statistics.iterations, 3 * 450);  // every island runs the whole budget
  o.threads = 0;
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
}

TEST(Solve, SeveralStartsKeepTheShortestFirstTour) {
  // pcb442 with radius 3.5: the deterministic cheapest insertion leads to a poorer first tour
  // (152.24 after its descent and skeleton rounds) than the best of eight starts (148.44).
  ReadOptions radius;
  radius.radius = 3.5;
  const Instance inst =
      read_instance(testing::shared_path("benchmarks/mennell/pcb442.cetsp"), radius);
  SolveOptions o = budget(0, 1);
  o.population = 1;  // one search: its first tours alone
  const SolveResult one = solve(inst, o);
  EXPECT_EQ(one.statistics.starts, 1);
  o.starts = 8;
  const SolveResult eight = solve(inst, o);
  const SolveResult again = solve(inst, o);
  expect_valid_tour(inst, eight.tour);
  EXPECT_EQ(eight.statistics.starts, 8);
  EXPECT_LT(eight.tour.length, one.tour.length * (1 - 1e-3));
  EXPECT_EQ(eight.tour.order, again.tour.order);
  EXPECT_EQ(eight.tour.length, again.tour.length);
  o.initial_order = one.tour.order;  // a warm start is the only start: more are refused
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
  o.starts = 1;
  EXPECT_EQ(solve(inst, o).statistics.starts, 1);
  o.initial_order.clear();
  o.starts = 0;
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
}

TEST(Solve, PopulationIsDeterministicAndCountsEveryIteration) {
  // The first search alone until it stalls (250 iterations without a shorter tour; team2_200's
  // optimum comes early), then three searches from three first tours, turns of 50 iterations,
  // crossovers after each round, the shortest alone for the second half: the same tour twice,
  // the budget shared among them.
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team2_200.cetsp"));
  SolveOptions o = budget(1200, 5);
  o.population = 3;
  const SolveResult a = solve(inst, o);
  const SolveResult b = solve(inst, o);
  expect_valid_tour(inst, a.tour);
  EXPECT_EQ(a.tour.order, b.tour.order);
  EXPECT_EQ(a.tour.length, b.tour.length);
  EXPECT_EQ(a.statistics.iterations, 1200);
  EXPECT_EQ(a.statistics.starts, 3);
  EXPECT_EQ(a.stop_reason, "iteration limit");
  o.population = 0;  // automatic: the population
  EXPECT_EQ(solve(inst, o).tour.length, a.tour.length);
  // Half a budget of 400 is spent before the first search could stall: it is the single search.
  o = budget(400, 5);
  o.population = 3;
  const SolveResult short_population = solve(inst, o);
  EXPECT_EQ(short_population.statistics.starts, 1);
  o.population = 1;
  const SolveResult one = solve(inst, o);
  expect_valid_tour(inst, one.tour);
  EXPECT_EQ(one.statistics.starts, 1);
  EXPECT_EQ(one.statistics.iterations, 400);
  EXPECT_EQ(one.tour.order, short_population.tour.order);
  EXPECT_EQ(one.tour.length, short_population.tour.length);
  o.population = -1;
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
  o.population = 3;
  o.threads = 2;
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
  o.threads = 1;
  o.method = "exact";
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
}

TEST(Solve, InitialOrderIsWhereTheSearchStarts) {
  // An instance whose first descent (no iterations) does not reach what 300 iterations find
  // (270.67 against 270.05; bubbles3's descent has found the same tour since the skeleton search
  // moves longer runs of corners).
  const Instance inst =
      read_instance(testing::shared_path("benchmarks/mennell/concentricCircles3.cetsp"));
  const SolveResult first = solve(inst, budget(300, 3));
  SolveOptions o = budget(0, 9);
  o.initial_order = first.tour.order;
  const SolveResult again = solve(inst, o);
  expect_valid_tour(inst, again.tour);
  // Local search from that order only improves it; the Hilbert start without search is worse.
  EXPECT_LE(again.tour.length, first.tour.length * (1 + 1e-9));
  EXPECT_GT(solve(inst, budget(0, 9)).tour.length, again.tour.length);
  o.initial_order.pop_back();
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
  o.initial_order.push_back(o.initial_order.front());
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
}

TEST(Solve, OneDisk) {
  const Instance inst = testing::disks({{1, 2, 3}});
  const SolveResult r = solve(inst, budget(10));
  EXPECT_EQ(r.tour.length, 0.0);
  EXPECT_EQ(r.status, "optimal");
  expect_valid_tour(inst, r.tour);
}

TEST(Solve, TwoDisksAreProvenOptimal) {
  const Instance inst = testing::disks({{0, 0, 1}, {10, 0, 2}});
  const SolveResult r = solve(inst, budget(10));
  EXPECT_NEAR(r.tour.length, 14.0, 1e-8);
  EXPECT_EQ(r.status, "optimal");
  ASSERT_TRUE(r.lower_bound);
  EXPECT_LE(*r.lower_bound, r.tour.length);
  EXPECT_NEAR(*r.lower_bound, 14.0, 1e-7);
}

TEST(Solve, IdenticalDisks) {
  const Instance inst = testing::disks({{5, 5, 1}, {5, 5, 1}, {5, 5, 1}, {5, 5, 1}});
  const SolveResult r = solve(inst, budget(10));
  EXPECT_EQ(r.tour.length, 0.0);
  EXPECT_EQ(r.status, "optimal");
  expect_valid_tour(inst, r.tour);
}

TEST(Solve, DisksSharingOnePoint) {
  const Instance inst =
      testing::disks({{1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {0, -1, 1}, {0.7, 0.7, 1}, {-0.6, 0.8, 1}});
  const SolveResult r = solve(inst, budget(50));
  EXPECT_LT(r.tour.length, 1e-6);
  expect_valid_tour(inst, r.tour);
}

TEST(Solve, PointsOnlyIsTheTsp) {
  // Corners of a 2 x 1 grid of unit squares: the optimal tour is the perimeter, 6.
  const Instance inst =
      testing::disks({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}});
  const SolveResult r = solve(inst, budget(100));
  EXPECT_NEAR(r.tour.length, 6.0, 1e-9);
}

TEST(Solve, DominatedDisksAreServedByTheirChild) {
  const Instance inst = testing::disks({{0, 0, 50}, {0, 0, 1}, {10, 0, 1}, {5, 8, 1}, {10, 0, 30}});
  const SolveResult r = solve(inst, budget(50));
  EXPECT_EQ(r.statistics.dominated_targets, 2);
  expect_valid_tour(inst, r.tour);
}

TEST(Solve, UnknownMethodIsRefused) {
  const Instance inst = testing::disks({{0, 0, 1}, {3, 0, 1}});
  SolveOptions o = budget(1);
  o.method = "magic";
  EXPECT_THROW(solve(inst, o), std::invalid_argument);
}

// An option the chosen method would ignore is an error, naming the option; the same option
// with the method it belongs to is accepted.
TEST(Solve, OptionsOfAnotherMethodAreRefused) {
  const Instance inst = testing::disks({{0, 0, 1}, {5, 0, 1}, {5, 5, 1}, {0, 5, 1}});
  struct Case {
    const char* method;
    void (*set)(SolveOptions&);
    const char* names;
  };
  const Case cases[] = {
      {"heuristic", [](SolveOptions& o) { o.milp.arcs = 6; }, "--arcs"},
      {"exact", [](SolveOptions& o) { o.milp.formulation = "linked"; }, "--formulation"},
      {"cutting-plane", [](SolveOptions& o) { o.milp.heuristic_start = false; }, "--nn-start"},
      {"t0", [](SolveOptions& o) { o.milp.free_points = false; }, "--keep-sectors"},
      {"two-phase", [](SolveOptions& o) { o.milp.t0_algorithm = "B-BB"; }, "--t0-algorithm"},
      {"heuristic", [](SolveOptions& o) { o.exact.gap = 1e-3; }, "--gap"},
      {"two-phase", [](SolveOptions& o) { o.exact.incumbent_seconds = 1.0; }, "--incumbent-time"},
      {"two-phase", [](SolveOptions& o) { o.threads = 2; }, "--threads"},
      {"cutting-plane", [](SolveOptions& o) { o.starts = 2; }, "--starts"},
      {"two-phase", [](SolveOptions& o) { o.target_length = 100.0; }, "--target-length"},
      {"t0", [](SolveOptions&) {}, "--max-iterations"},  // budget(10) below
      {"t0",
       [](SolveOptions& o) {
         o.initial_order = {0, 1, 2, 3};
       },
       "initial tour"},
  };
  for (const Case& c : cases) {
    SolveOptions o = budget(10);
    o.method = c.method;
    c.set(o);
    try {
      solve(inst, o);
      ADD_FAILURE() << c.names << " with method " << c.method << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.names), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.method), std::string::npos) << e.what();
    }
  }
  // --starts builds first tours, which an initial tour replaces.
  for (const char* method : {"heuristic", "exact"}) {
    SolveOptions o = budget(10);
    o.method = method;
    o.starts = 2;
    o.initial_order = {0, 1, 2, 3};
    try {
      solve(inst, o);
      ADD_FAILURE() << "--starts with an initial tour was accepted (" << method << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--starts"), std::string::npos) << e.what();
    }
  }
  SolveOptions o;
  o.time_limit = 5.0;
  o.method = "two-phase";
  o.milp.arcs = 6;
  o.milp.heuristic_start = false;
  EXPECT_NO_THROW(solve(inst, o));
  o = budget(10);
  o.method = "exact";
  o.exact.gap = 1e-4;
  o.threads = 2;
  o.starts = 2;
  EXPECT_NO_THROW(solve(inst, o));
}

TEST(Solve, StopFlagEndsTheSearchWithATour) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team1_100.cetsp"));
  std::atomic<bool> stop{true};
  SolveOptions o;
  o.time_limit = 0;
  o.stop = &stop;
  const SolveResult r = solve(inst, o);
  EXPECT_EQ(r.stop_reason, "interrupted");
  expect_valid_tour(inst, r.tour);
}

TEST(Solve, TargetLengthStopsEarly) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team1_100.cetsp"));
  SolveOptions o;
  o.time_limit = 30;
  o.target_length = 1e9;
  const SolveResult r = solve(inst, o);
  EXPECT_EQ(r.stop_reason, "target length");
}

// The exact method stops too once its incumbent is that short, with the bound it has then.
TEST(Solve, TargetLengthStopsTheExactMethod) {
  const Instance inst = read_instance(testing::shared_path("benchmarks/mennell/team3_300.cetsp"));
  SolveOptions o;
  o.method = "exact";
  o.time_limit = 60;
  o.target_length = 1e9;
  const SolveResult r = solve(inst, o);
  EXPECT_EQ(r.stop_reason, "target length");
  EXPECT_EQ(r.status, "feasible");
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LT(*r.lower_bound, r.tour.length);
  expect_valid_tour(inst, r.tour);
}

}  // namespace
}  // namespace tspcn
