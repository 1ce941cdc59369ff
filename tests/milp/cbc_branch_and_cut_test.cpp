// Branch and cut with lazy rows: a TSP stated by its degree rows only, its subtour cuts given by
// a separator. The failure it guards against is silent: CBC ignoring the lazy rows still returns
// an "optimal" answer, the assignment's two short cycles, so the test tells them apart by the
// objective and by the tour.
#include "milp/cbc_branch_and_cut.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <coin/OsiClpSolverInterface.hpp>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "milp/cbc_common.hpp"
#include "milp/root_cut_loop.hpp"

namespace tspcn::milp {
namespace {

struct Cities {
  std::vector<double> x, y;
  int size() const { return static_cast<int>(x.size()); }
  double d(int i, int j) const { return std::hypot(x[i] - x[j], y[i] - y[j]); }
};

// Two triangles far apart, plus a lone city near each: without subtour cuts the cheapest
// 2-matching is two cycles.
Cities two_clusters() {
  return {{0, 1, 0, 1.5, 20, 21, 20, 21.5}, {0, 0, 1, 1, 0, 0, 1, 1}};
}

double brute_force_tour(const Cities& c) {
  std::vector<int> order(c.size());
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    double length = 0.0;
    for (int k = 0; k < c.size(); ++k) length += c.d(order[k], order[(k + 1) % c.size()]);
    best = std::min(best, length);
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

// Undirected edge variables x_ij (i < j), degree rows sum x = 2.
struct TspModel {
  Model model;
  std::vector<int> a, b;
};

TspModel tsp_model(const Cities& c) {
  TspModel t;
  for (int i = 0; i < c.size(); ++i)
    for (int j = i + 1; j < c.size(); ++j) {
      t.model.add_binary("x_" + std::to_string(i) + "_" + std::to_string(j), c.d(i, j));
      t.a.push_back(i);
      t.b.push_back(j);
    }
  for (int i = 0; i < c.size(); ++i) {
    Constraint degree{"degree_" + std::to_string(i), {}, 2.0, 2.0};
    for (std::size_t e = 0; e < t.a.size(); ++e)
      if (t.a[e] == i || t.b[e] == i) degree.terms.push_back({static_cast<int>(e), 1.0});
    t.model.add_constraint(std::move(degree));
  }
  return t;
}

// The cities reached from city 0 along edges of value above one half.
std::vector<char> component_of_zero(const TspModel& t, int n, const std::vector<double>& v) {
  std::vector<char> seen(n, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (std::size_t e = 0; e < t.a.size(); ++e) {
      if (v[e] <= 0.5) continue;
      const int other = t.a[e] == i ? t.b[e] : t.b[e] == i ? t.a[e] : -1;
      if (other >= 0 && !seen[other]) seen[other] = 1, stack.push_back(other);
    }
  }
  return seen;
}

// Subtour cut x(delta(S)) >= 2 for the component of city 0 when it is not every city.
Separator subtour_separator(const TspModel& t, int n, int* calls) {
  return [&t, n, calls](const std::vector<double>& v, int) {
    ++*calls;
    const std::vector<char> in = component_of_zero(t, n, v);
    std::vector<LazyRow> rows;
    if (std::count(in.begin(), in.end(), 1) == n) return rows;
    LazyRow row;
    for (std::size_t e = 0; e < t.a.size(); ++e)
      if (in[t.a[e]] != in[t.b[e]]) row.terms.push_back({static_cast<int>(e), 1.0});
    row.lower = 2.0;
    rows.push_back(std::move(row));
    return rows;
  };
}

TEST(CbcBranchAndCut, LazySubtourCutsGiveTheOptimalTour) {
  const Cities c = two_clusters();
  const TspModel t = tsp_model(c);
  int calls = 0;
  const CbcResult r = solve_with_branch_and_cut(t.model, subtour_separator(t, c.size(), &calls),
                                                BranchCutOptions{});
  ASSERT_TRUE(r.has_solution) << r.status;
  EXPECT_EQ(r.status, "optimal");
  EXPECT_NEAR(r.objective, brute_force_tour(c), 1e-6);
  const std::vector<char> in = component_of_zero(t, c.size(), r.values);
  EXPECT_EQ(std::count(in.begin(), in.end(), 1), c.size());  // one tour, not two cycles
}

TEST(CbcBranchAndCut, WithoutTheLazyRowsTheAnswerIsTwoCycles) {
  // The control: the same model with a separator that adds nothing is the 2-matching, shorter
  // than any tour; the test above can only pass if its rows were used.
  const Cities c = two_clusters();
  const TspModel t = tsp_model(c);
  const CbcResult r = solve_with_branch_and_cut(
      t.model, [](const std::vector<double>&, int) { return std::vector<LazyRow>{}; },
      BranchCutOptions{});
  ASSERT_TRUE(r.has_solution);
  EXPECT_LT(r.objective, brute_force_tour(c) - 1.0);
  const std::vector<char> in = component_of_zero(t, c.size(), r.values);
  EXPECT_LT(std::count(in.begin(), in.end(), 1), c.size());
}

TEST(CbcBranchAndCut, ACutoffAtTheOptimumLeavesNoSolution) {
  const Cities c = two_clusters();
  const TspModel t = tsp_model(c);
  int calls = 0;
  BranchCutOptions o;
  o.cutoff = brute_force_tour(c) - 1e-7;
  const CbcResult r = solve_with_branch_and_cut(t.model, subtour_separator(t, c.size(), &calls), o);
  EXPECT_FALSE(r.has_solution);
  EXPECT_EQ(r.status, "infeasible");
}

// Random cities: with a cutoff a little above the optimum, the root loop before CBC removes the
// columns whose reduced cost shows them useless; the answer is still the optimal tour, its
// values on the model's columns (one tour through every city, the objective its length).
TEST(CbcBranchAndCut, ACutoffAboveTheOptimumKeepsTheOptimalTourAfterColumnsAreRemoved) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0);
  for (int trial = 0; trial < 6; ++trial) {
    Cities c;
    for (int i = 0; i < 8; ++i) c.x.push_back(coordinate(rng)), c.y.push_back(coordinate(rng));
    const TspModel t = tsp_model(c);
    const double best = brute_force_tour(c);
    int calls = 0;
    BranchCutOptions o;
    o.cutoff = best * (trial % 2 == 0 ? 1.001 : 1.1);
    const CbcResult r =
        solve_with_branch_and_cut(t.model, subtour_separator(t, c.size(), &calls), o);
    ASSERT_TRUE(r.has_solution) << r.status;
    EXPECT_NEAR(r.objective, best, 1e-6);
    ASSERT_EQ(r.values.size(), t.a.size());
    double length = 0.0;
    for (std::size_t e = 0; e < t.a.size(); ++e) length += r.values[e] * c.d(t.a[e], t.b[e]);
    EXPECT_NEAR(length, best, 1e-6);
    const std::vector<char> in = component_of_zero(t, c.size(), r.values);
    EXPECT_EQ(std::count(in.begin(), in.end(), 1), c.size());
  }
}

// The root loop shows its progress: with log on, one line a round when the interval is 0 (each
// naming its round and bound, the bounds never falling), none with log off; the same rounds.
TEST(RootCutLoop, PrintsAProgressLineEachIntervalWhenLogging) {
  const Cities c = two_clusters();
  const TspModel t = tsp_model(c);
  const auto run = [&](bool log, std::string& printed) {
    OsiClpSolverInterface solver;
    load_model(t.model, solver);
    solver.messageHandler()->setLogLevel(0);
    ColumnMap map(static_cast<int>(t.model.variables().size()));
    int calls = 0;
    testing::internal::CaptureStdout();
    const RootLoopOutcome out =
        run_root_cut_loop(solver, subtour_separator(t, c.size(), &calls), kInfinity, 0.0,
                          std::chrono::steady_clock::now(), 100, map, log, 0.0);
    printed = testing::internal::GetCapturedStdout();
    return out;
  };
  std::string quiet, logged;
  const RootLoopOutcome a = run(false, quiet), b = run(true, logged);
  EXPECT_TRUE(quiet.empty()) << quiet;
  ASSERT_GE(b.rounds, 1);  // the two triangles need one subtour cut
  EXPECT_EQ(a.rounds, b.rounds);
  std::istringstream lines(logged);
  std::string line;
  int count = 0;
  double last = -1e300;
  while (std::getline(lines, line)) {
    int round = -1;
    double bound = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "root cut loop: round %d, bound %lf", &round, &bound), 2)
        << line;
    EXPECT_EQ(round, count);
    EXPECT_GE(bound, last - 1e-9);
    last = bound;
    ++count;
  }
  EXPECT_EQ(count, b.rounds + 1);  // before each round's rows, and on the LP that needs none
}

TEST(ColumnMap, RemovesColumnsAndMapsValuesAndRowsBothWays) {
  ColumnMap map(5);
  map.remove({1, 3});
  ASSERT_EQ(map.kept(), 3);
  EXPECT_EQ(map.original(0), 0);
  EXPECT_EQ(map.original(1), 2);
  EXPECT_EQ(map.original(2), 4);
  const double kept[] = {0.5, 1.0, 0.25};
  EXPECT_EQ(map.expand(kept), (std::vector<double>{0.5, 0.0, 1.0, 0.0, 0.25}));
  const LazyRow row = map.restrict(LazyRow{{{0, 1.0}, {1, 2.0}, {4, -1.0}}, 1.0, 3.0});
  ASSERT_EQ(row.terms.size(), 2u);
  EXPECT_EQ(row.terms[0].variable, 0);
  EXPECT_EQ(row.terms[1].variable, 2);
  EXPECT_EQ(row.terms[1].coefficient, -1.0);
  EXPECT_EQ(row.lower, 1.0);
  EXPECT_EQ(row.upper, 3.0);
  map.remove({4});
  EXPECT_EQ(map.kept(), 2);
  EXPECT_EQ(map.original(1), 2);
}

TEST(CbcBranchAndCut, RefusesPrioritiesOfTheWrongSize) {
  const TspModel t = tsp_model(two_clusters());
  BranchCutOptions o;
  o.priorities = {1, 2};
  EXPECT_THROW(
      solve_with_branch_and_cut(
          t.model, [](const std::vector<double>&, int) { return std::vector<LazyRow>{}; }, o),
      std::invalid_argument);
}

}  // namespace
}  // namespace tspcn::milp
